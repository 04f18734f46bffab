#include "io/Dict.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace dem {

namespace {

/// Edit distance counting a swap of two neighbouring letters as one edit ("mni" -> "min").
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev2(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

/// How far a misspelling may be from the key it stands for: short keys need a close match.
std::size_t typoLimit(const std::string& key) {
    return key.size() <= 4 ? 1 : key.size() <= 8 ? 2 : 3;
}

/// yaml-cpp keeps repeated keys and reads only the first: refuse them.
void rejectDuplicateKeys(const YAML::Node& n, const std::string& file) {
    if (n.IsSequence()) {
        for (const auto& item : n)
            rejectDuplicateKeys(item, file);
        return;
    }
    if (!n.IsMap()) return;
    std::set<std::string> seen;
    for (const auto& kv : n) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
        if (!k.empty() && !seen.insert(k).second)
            throw CaseError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ":" +
                            std::to_string(kv.first.Mark().column + 1) + ": duplicate key '" + k +
                            "' (each key may appear once in a mapping)");
        rejectDuplicateKeys(kv.second, file);
    }
}

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

Dict::Dict(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

Dict Dict::load(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw CaseError(file + ": cannot open the case file");
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::ParserException& e) {
        std::vector<std::string> lines;
        for (std::string text; std::getline(in, text) && lines.size() <= std::size_t(e.mark.line);)
            lines.push_back(text);
        // a tab in the indentation is the usual cause and yaml-cpp does not always say so
        std::string hint;
        for (std::size_t n = 0; n < lines.size() && hint.empty(); ++n) {
            if (lines[n].find('\t') < lines[n].find_first_not_of(" \t"))
                hint = " (line " + std::to_string(n + 1) +
                       " is indented with a tab; YAML indents with spaces only)";
        }
        // an unclosed bracket is noticed only at the next token: name the line that opened it
        std::vector<std::pair<char, std::size_t>> open;
        for (std::size_t n = 0; n < lines.size() && hint.empty(); ++n) {
            char quote = 0;
            for (std::size_t k = 0; k < lines[n].size(); ++k) {
                const char ch = lines[n][k];
                if (quote) {
                    if (ch == quote) quote = 0;
                } else if (ch == '"' || ch == '\'') {
                    quote = ch;
                } else if (ch == '#' && (k == 0 || lines[n][k - 1] == ' ')) {
                    break;
                } else if (ch == '[' || ch == '{') {
                    open.emplace_back(ch, n + 1);
                } else if ((ch == ']' || ch == '}') && !open.empty()) {
                    open.pop_back();
                }
            }
        }
        if (hint.empty() && !open.empty() && open.front().second <= std::size_t(e.mark.line))
            hint = std::string(" (the '") + open.front().first + "' on line " +
                   std::to_string(open.front().second) + " is never closed)";
        throw CaseError(file + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg + hint);
    }
    if (root.IsNull())
        throw CaseError(file + ": the case file is empty; expected a YAML mapping of sections "
                               "(time, materials, particles, walls, interactions, ...)");
    if (!root.IsMap())
        throw CaseError(file + ":" + std::to_string(root.Mark().line + 1) +
                        ": expected a YAML mapping of sections at the top level, got " +
                        (root.IsSequence() ? "a list" : "a single value"));
    rejectDuplicateKeys(root, file);
    return Dict(root, file, "");
}

std::string Dict::keyPath(const std::string& key) const {
    if (path_.empty()) return key;
    if (key.empty()) return path_;
    return path_ + "." + key;
}

std::string Dict::where(const std::string& key) const {
    YAML::Mark m = node_.Mark();
    if (!key.empty() && node_.IsMap()) {
        for (const auto& kv : node_) {
            if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
            // the key's line; the value's column when it starts there (a block value, or an
            // empty one, is marked at the next token)
            m = kv.first.Mark();
            if (!kv.second.IsNull() && kv.second.Mark().line == m.line) m = kv.second.Mark();
            break;
        }
    }
    if (m.line < 0) return file_;
    return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void Dict::fail(const std::string& key, const std::string& expected) const {
    std::string got;
    if (has(key)) got = ", got " + describeValue(key);
    const std::string message = "key '" + keyPath(key) + "': expected " + expected + got;
    if (!present(key)) failMisspelt(key, message);
    throw CaseError(where(key) + ": " + message);
}

std::string Dict::nearMiss(const std::string& key) const {
    // a key never read that is an edit or two from the missing one
    const std::size_t limit = typoLimit(key);
    std::string best;
    std::size_t bestD = limit + 1;
    for (const std::string& k : keys()) {
        if (k == key || used_->count(k)) continue;
        const std::size_t d = editDistance(k, key);
        if (d < bestD) bestD = d, best = k;
    }
    return best;
}

void Dict::failMisspelt(const std::string& key, const std::string& message) const {
    const std::string typo = nearMiss(key);
    if (typo.empty()) return;
    throw CaseError(where(typo) + ": unknown key '" + keyPath(typo) + "' (did you mean '" + key +
                    "'?); " + message);
}

void Dict::requireOneOf(const std::vector<std::string>& keys, const std::string& message) const {
    std::size_t n = 0;
    for (const std::string& k : keys)
        n += has(k) ? 1 : 0;
    if (n == 1) return;
    if (n == 0)
        for (const std::string& k : keys)
            failMisspelt(k, message);
    failHere(message);
}

void Dict::failHere(const std::string& message) const {
    throw CaseError(where() + ": " + (path_.empty() ? std::string("case") : "'" + path_ + "'") +
                    ": " + message);
}

std::string Dict::describeValue(const std::string& key) const {
    const YAML::Node n = node_[key];
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) {
        std::string items;
        for (const auto& item : n) {
            if (!item.IsScalar() || n.size() > 6) return "a list";
            items += (items.empty() ? "" : ", ") + item.Scalar();
        }
        return "[" + items + "]";
    }
    if (n.IsMap()) return "a mapping";
    return "nothing";
}

bool Dict::has(const std::string& key) const {
    used_->insert(key); // asking for a key makes it a valid one here
    return node_.IsMap() && node_[key] && !node_[key].IsNull();
}
bool Dict::present(const std::string& key) const {
    return node_.IsMap() && node_[key];
}
bool Dict::isMap(const std::string& key) const {
    return has(key) && node_[key].IsMap();
}
bool Dict::isList(const std::string& key) const {
    return has(key) && node_[key].IsSequence();
}

std::vector<std::string> Dict::keys() const {
    std::vector<std::string> out;
    if (!node_.IsMap()) return out;
    for (const auto& kv : node_) {
        // YAML allows a list or a mapping as a key ("{[a]: 1}", "? [a]"); a case never does
        if (!kv.first.IsScalar())
            throw CaseError(where() + ": in '" + (path_.empty() ? std::string("the file") : path_) +
                            "', a key that is not a name (a list or mapping used as a key; " +
                            "check the brackets)");
        out.push_back(kv.first.Scalar());
    }
    return out;
}

YAML::Node Dict::node(const std::string& key) const {
    used_->insert(key);
    if (!has(key)) {
        if (present(key)) fail(key, "a value (it is empty)");
        failMisspelt(key, "missing key '" + keyPath(key) + "'");
        throw CaseError(where() + ": missing key '" + keyPath(key) + "'");
    }
    return node_[key];
}

double Dict::getDouble(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsScalar()) fail(key, "a number");
    double v;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) fail(key, "a number");
    // yaml-cpp accepts "1.5abc"? No, but it accepts "inf"/"nan" which we refuse above.
    return v;
}
double Dict::getDouble(const std::string& key, double fallback) const {
    used_->insert(key);
    return present(key) ? getDouble(key) : fallback;
}
double Dict::getPositive(const std::string& key) const {
    const double v = getDouble(key);
    if (!(v > 0.0)) fail(key, "a positive number");
    return v;
}
double Dict::getPositive(const std::string& key, double fallback) const {
    used_->insert(key);
    return present(key) ? getPositive(key) : fallback;
}
double Dict::getNonNegative(const std::string& key, double fallback) const {
    used_->insert(key);
    if (!present(key)) return fallback;
    const double v = getDouble(key);
    if (!(v >= 0.0)) fail(key, "a number >= 0");
    return v;
}
double Dict::getInRange(const std::string& key, double lo, double hi) const {
    const double v = getDouble(key);
    if (!(v >= lo && v <= hi)) fail(key, "a number in [" + fmt(lo) + ", " + fmt(hi) + "]");
    return v;
}
double Dict::getInRange(const std::string& key, double lo, double hi, double fallback) const {
    used_->insert(key);
    return present(key) ? getInRange(key, lo, hi) : fallback;
}
long Dict::getInt(const std::string& key) const {
    const YAML::Node n = node(key);
    long v;
    if (!n.IsScalar() || !YAML::convert<long>::decode(n, v)) fail(key, "an integer");
    return v;
}
long Dict::getInt(const std::string& key, long fallback) const {
    used_->insert(key);
    return present(key) ? getInt(key) : fallback;
}
bool Dict::getBool(const std::string& key, bool fallback) const {
    used_->insert(key);
    if (!present(key)) return fallback;
    const YAML::Node n = node(key);
    bool v;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "true or false");
    return v;
}
std::string Dict::getString(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsScalar()) fail(key, "a word or a string");
    return n.Scalar();
}
std::string Dict::getString(const std::string& key, const std::string& fallback) const {
    used_->insert(key);
    return present(key) ? getString(key) : fallback;
}
std::string Dict::getChoice(const std::string& key, const std::vector<std::string>& choices) const {
    const std::string v = getString(key);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
        std::string list;
        for (const auto& c : choices)
            list += (list.empty() ? "" : ", ") + c;
        fail(key, "one of: " + list);
    }
    return v;
}
std::string Dict::getChoice(const std::string& key, const std::vector<std::string>& choices,
                            const std::string& fallback) const {
    used_->insert(key);
    return present(key) ? getChoice(key, choices) : fallback;
}
Vec3 Dict::getVec3(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsSequence() || n.size() != 3) fail(key, "a list of three numbers [x, y, z]");
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
        if (!n[k].IsScalar() || !YAML::convert<double>::decode(n[k], v[k]) || !std::isfinite(v[k]))
            fail(key, "a list of three numbers [x, y, z]");
    }
    return v;
}
Vec3 Dict::getVec3(const std::string& key, const Vec3& fallback) const {
    used_->insert(key);
    return present(key) ? getVec3(key) : fallback;
}
std::vector<double> Dict::getDoubleList(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsSequence()) fail(key, "a list of numbers");
    std::vector<double> out;
    for (std::size_t k = 0; k < n.size(); ++k) {
        double v;
        if (!n[k].IsScalar() || !YAML::convert<double>::decode(n[k], v) || !std::isfinite(v))
            fail(key, "a list of numbers");
        out.push_back(v);
    }
    return out;
}

std::vector<std::string> Dict::getStringList(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsSequence()) fail(key, "a list of names");
    std::vector<std::string> out;
    for (std::size_t k = 0; k < n.size(); ++k) {
        if (!n[k].IsScalar()) fail(key, "a list of names");
        out.push_back(n[k].Scalar());
    }
    return out;
}

Dict Dict::sub(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsMap()) fail(key, "a mapping of keys");
    return Dict(n, file_, keyPath(key));
}
Dict Dict::subOrEmpty(const std::string& key) const {
    used_->insert(key);
    if (!has(key)) return Dict(YAML::Node(YAML::NodeType::Map), file_, keyPath(key));
    return sub(key);
}
std::vector<Dict> Dict::list(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n.IsSequence()) fail(key, "a list");
    std::vector<Dict> out;
    for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string p = keyPath(key) + "[" + std::to_string(k) + "]";
        if (!n[k].IsMap())
            throw CaseError(file_ + ":" + std::to_string(n[k].Mark().line + 1) + ": '" + p +
                            "': expected a mapping of keys");
        out.emplace_back(n[k], file_, p);
    }
    return out;
}

void Dict::rejectUnknown(const std::vector<std::string>& valid) const {
    used_->insert(valid.begin(), valid.end());
    rejectUnknown();
}

void Dict::rejectUnknown() const {
    for (const std::string& k : keys()) {
        if (used_->count(k)) continue;
        std::string best;
        std::size_t bestD = 1000;
        for (const std::string& u : *used_) {
            const std::size_t d = editDistance(k, u);
            if (d < bestD) bestD = d, best = u;
        }
        std::string valid;
        for (const std::string& u : *used_)
            valid += (valid.empty() ? "" : ", ") + u;
        std::string hint =
            (bestD <= typoLimit(k) && !best.empty()) ? " (did you mean '" + best + "'?)" : "";
        throw CaseError(where(k) + ": unknown key '" + keyPath(k) + "'" + hint +
                        "; valid keys here: " + valid);
    }
}

} // namespace dem
