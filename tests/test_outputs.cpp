// ctest-label: unit
// Output files of demRun: particles/particles.xdmf is well-formed XML, a temporal collection whose
// DataItems name HDF5 datasets that exist with the stated dimensions and number types; and no
// output is ever left half-written when the run is killed (SIGKILL) at a random moment.
#include "TestSupport.hpp"

#include "output/Restart.hpp"
#include "output/SnapshotWriter.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <poll.h>
#include <random>
#include <set>
#include <sstream>
#include <sys/inotify.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// The case: 50 beads dropped in a box.

std::string tinyCase(const std::string& timeSection, const std::string& outputSection) {
    return "time:\n" + timeSection +
           "gravity: [0, 0, -9.81]\n"
           "materials:\n"
           "  glass: {density: 2500}\n"
           "  steel: {density: 7800}\n"
           "particles:\n"
           "  - material: glass\n"
           "    fill:\n"
           "      region: {type: box, min: [0, 0, 0], max: [0.03, 0.03, 0.03]}\n"
           "      diameter: {distribution: uniform, min: 0.003, max: 0.004}\n"
           "      count: 50\n"
           "      seed: 3\n"
           "walls:\n"
           "  - {name: box, type: box, material: steel, min: [0, 0, 0], max: [0.03, 0.03, 0.05]}\n"
           "interactions:\n"
           "  - between: [glass, glass]\n"
           "    model: linearSpringDashpot\n"
           "    targetOverlap: 0.003\n"
           "    impactVelocity: 1.5\n"
           "    restitution: 0.6\n"
           "    friction: 0.5\n"
           "  - between: [glass, steel]\n"
           "    model: linearSpringDashpot\n"
           "    targetOverlap: 0.003\n"
           "    impactVelocity: 1.5\n"
           "    restitution: 0.6\n"
           "    friction: 0.3\n"
           "output:\n" +
           outputSection;
}

void writeText(const fs::path& p, const std::string& s) {
    std::ofstream f(p);
    f << s;
}

using demtest::readText;
using demtest::shellQuote;

int runDem(const fs::path& dir, const std::string& extra = "") {
    return demtest::shell(shellQuote(DEM_RUN_EXE) + " " + shellQuote(dir.string()) +
                          " -threads 1 -quiet " + extra + " > " +
                          shellQuote((dir / "log.txt").string()) + " 2>&1");
}

// ---------------------------------------------------------------------------------------------
// A minimal XML reader: elements, attributes, text; skips the prolog (<?xml?>, <!DOCTYPE [..]>)
// and comments. Enough to check that the XDMF is well-formed and to walk it.

struct XNode {
    std::string name;
    std::map<std::string, std::string> attr;
    std::vector<std::unique_ptr<XNode>> kids;
    std::string text;

    std::vector<const XNode*> children(const std::string& n) const {
        std::vector<const XNode*> r;
        for (const auto& k : kids)
            if (k->name == n) r.push_back(k.get());
        return r;
    }
    std::string get(const std::string& key, const std::string& def = "") const {
        const auto it = attr.find(key);
        return it == attr.end() ? def : it->second;
    }
};

class XmlParser {
  public:
    explicit XmlParser(std::string s) : s_(std::move(s)) {}

    /// Parses the document; on failure returns null and sets error().
    std::unique_ptr<XNode> parse() {
        try {
            skipMisc(true);
            auto root = element();
            skipMisc(false);
            if (pos_ != s_.size()) fail("content after the root element");
            return root;
        } catch (const std::runtime_error& e) {
            err_ = e.what();
            return nullptr;
        }
    }
    const std::string& error() const { return err_; }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        std::size_t line =
            1 +
            std::count(s_.begin(), s_.begin() + static_cast<long>(std::min(pos_, s_.size())), '\n');
        throw std::runtime_error("XML line " + std::to_string(line) + ": " + what);
    }
    bool at(const char* lit) const { return s_.compare(pos_, std::strlen(lit), lit) == 0; }
    void expect(const char* lit) {
        if (!at(lit)) fail(std::string("expected '") + lit + "'");
        pos_ += std::strlen(lit);
    }
    void skipSpace() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_])))
            ++pos_;
    }
    void skipPast(const char* lit) {
        const std::size_t e = s_.find(lit, pos_);
        if (e == std::string::npos) fail(std::string("unterminated construct, no '") + lit + "'");
        pos_ = e + std::strlen(lit);
    }
    /// Whitespace, comments, processing instructions; a DOCTYPE only in the prolog.
    void skipMisc(bool prolog) {
        for (;;) {
            skipSpace();
            if (at("<!--")) {
                skipPast("-->");
            } else if (at("<?")) {
                skipPast("?>");
            } else if (prolog && at("<!DOCTYPE")) {
                // up to the closing '>' outside an internal subset [...]
                int bracket = 0;
                for (;; ++pos_) {
                    if (pos_ >= s_.size()) fail("unterminated DOCTYPE");
                    if (s_[pos_] == '[') ++bracket;
                    if (s_[pos_] == ']') --bracket;
                    if (s_[pos_] == '>' && bracket == 0) break;
                }
                ++pos_;
            } else {
                return;
            }
        }
    }
    std::string name() {
        const std::size_t b = pos_;
        auto ok = [](char c, bool first) {
            return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' ||
                   (!first &&
                    (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.'));
        };
        while (pos_ < s_.size() && ok(s_[pos_], pos_ == b))
            ++pos_;
        if (pos_ == b) fail("expected a name");
        return s_.substr(b, pos_ - b);
    }
    static std::string decode(const std::string& raw) {
        static const std::pair<const char*, char> ents[] = {
            {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
        std::string out;
        for (std::size_t i = 0; i < raw.size();) {
            bool done = false;
            if (raw[i] == '&')
                for (const auto& [e, c] : ents)
                    if (raw.compare(i, std::strlen(e), e) == 0) {
                        out += c;
                        i += std::strlen(e);
                        done = true;
                        break;
                    }
            if (!done) out += raw[i++];
        }
        return out;
    }
    std::unique_ptr<XNode> element() {
        expect("<");
        auto n = std::make_unique<XNode>();
        n->name = name();
        for (;;) {
            const std::size_t before = pos_;
            skipSpace();
            if (at("/>")) {
                pos_ += 2;
                return n;
            }
            if (at(">")) {
                ++pos_;
                break;
            }
            if (pos_ == before)
                fail("expected whitespace before an attribute in <" + n->name + ">");
            const std::string key = name();
            skipSpace();
            expect("=");
            skipSpace();
            if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\''))
                fail("attribute value must be quoted");
            const char q = s_[pos_++];
            const std::size_t e = s_.find(q, pos_);
            if (e == std::string::npos) fail("unterminated attribute value");
            const std::string value = s_.substr(pos_, e - pos_);
            if (value.find('<') != std::string::npos) fail("'<' in an attribute value");
            if (!n->attr.emplace(key, decode(value)).second)
                fail("duplicate attribute " + key + " in <" + n->name + ">");
            pos_ = e + 1;
        }
        // content
        for (;;) {
            if (pos_ >= s_.size()) fail("unclosed <" + n->name + ">");
            if (at("<!--")) {
                skipPast("-->");
            } else if (at("</")) {
                pos_ += 2;
                const std::string close = name();
                if (close != n->name) fail("</" + close + "> closes <" + n->name + ">");
                skipSpace();
                expect(">");
                n->text = decode(n->text);
                return n;
            } else if (at("<")) {
                n->kids.push_back(element());
            } else {
                n->text += s_[pos_++];
            }
        }
    }

    std::string s_;
    std::size_t pos_ = 0;
    std::string err_;
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// ---------------------------------------------------------------------------------------------
// HDF5 helpers

struct H5Id {
    hid_t id;
    herr_t (*close)(hid_t);
    ~H5Id() {
        if (id >= 0) close(id);
    }
    operator hid_t() const { return id; }
};

void quietHdf5() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

bool readTimeAttr(hid_t f, double& t) {
    if (H5Aexists(f, "time") <= 0) return false;
    H5Id a{H5Aopen(f, "time", H5P_DEFAULT), H5Aclose};
    return a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, &t) >= 0;
}

/// "" if `file` is a complete snapshot: opens, holds every dataset with N rows and the stated
/// components, all readable, and the time/step attributes.
std::string checkSnapshotFile(const fs::path& file) {
    H5Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (f < 0) return file.filename().string() + ": does not open with HDF5";
    long long rows = -1;
    for (const auto& [field, comps] : dem::snapshotFields()) {
        if (H5Lexists(f, field.c_str(), H5P_DEFAULT) <= 0)
            return file.filename().string() + ": no dataset " + field;
        H5Id ds{H5Dopen2(f, field.c_str(), H5P_DEFAULT), H5Dclose};
        if (ds < 0) return file.filename().string() + ": dataset " + field + " does not open";
        H5Id sp{H5Dget_space(ds), H5Sclose};
        const int rank = H5Sget_simple_extent_ndims(sp);
        hsize_t dims[2] = {0, 0};
        H5Sget_simple_extent_dims(sp, dims, nullptr);
        if (rank != (comps == 1 ? 1 : 2) || (comps > 1 && dims[1] != static_cast<hsize_t>(comps)))
            return file.filename().string() + ": dataset " + field + " has the wrong shape";
        if (rows < 0) rows = static_cast<long long>(dims[0]);
        if (static_cast<long long>(dims[0]) != rows)
            return file.filename().string() + ": dataset " + field + " has a different length";
        std::vector<double> buf(static_cast<std::size_t>(dims[0]) * comps + 1);
        if (dims[0] > 0 &&
            H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
            return file.filename().string() + ": dataset " + field + " does not read";
    }
    double t;
    if (!readTimeAttr(f, t)) return file.filename().string() + ": no time attribute";
    if (H5Aexists(f, "step") <= 0) return file.filename().string() + ": no step attribute";
    return "";
}

std::vector<hsize_t> parseDims(const std::string& s) {
    std::vector<hsize_t> d;
    std::istringstream in(s);
    unsigned long long v;
    while (in >> v)
        d.push_back(v);
    if (!in.eof()) d.clear();
    return d;
}

/// "" if the DataItem names an existing dataset of the stated Dimensions, NumberType, Precision.
std::string checkDataItem(const fs::path& dir, const XNode& item, hsize_t* rowsOut) {
    const std::string ref = trim(item.text);
    const std::string what = "DataItem '" + ref + "'";
    if (item.get("Format", "XML") != "HDF") return what + ": Format is not HDF";
    const auto colon = ref.find(":/");
    if (colon == std::string::npos || colon == 0)
        return what + ": not of the form file.h5:/dataset";
    const std::string fname = ref.substr(0, colon), dname = ref.substr(colon + 2);
    if (fs::path(fname).is_absolute() || fname.find('/') != std::string::npos)
        return what + ": file should be named relative to the XDMF";
    const fs::path file = dir / fname;
    if (!fs::is_regular_file(file)) return what + ": file " + fname + " does not exist";
    H5Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (f < 0) return what + ": file does not open with HDF5";
    if (H5Lexists(f, dname.c_str(), H5P_DEFAULT) <= 0) return what + ": no such dataset";
    H5Id ds{H5Dopen2(f, dname.c_str(), H5P_DEFAULT), H5Dclose};
    if (ds < 0) return what + ": dataset does not open";

    const std::vector<hsize_t> stated = parseDims(item.get("Dimensions"));
    if (stated.empty()) return what + ": bad Dimensions '" + item.get("Dimensions") + "'";
    H5Id sp{H5Dget_space(ds), H5Sclose};
    const int rank = H5Sget_simple_extent_ndims(sp);
    std::vector<hsize_t> dims(rank > 0 ? rank : 0);
    if (rank > 0) H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
    if (dims != stated) {
        std::string d;
        for (auto v : dims)
            d += (d.empty() ? "" : " ") + std::to_string(v);
        return what + ": Dimensions '" + item.get("Dimensions") + "' but the dataset is '" + d +
               "'";
    }
    if (rowsOut) *rowsOut = dims[0];

    H5Id ty{H5Dget_type(ds), H5Tclose};
    const H5T_class_t cls = H5Tget_class(ty);
    const std::size_t size = H5Tget_size(ty);
    std::string nt;
    if (cls == H5T_FLOAT)
        nt = "Float";
    else if (cls == H5T_INTEGER)
        nt = H5Tget_sign(ty) == H5T_SGN_NONE ? "UInt" : "Int";
    else
        return what + ": dataset is neither float nor integer";
    const std::string statedNt = item.get("NumberType", item.get("DataType", "Float"));
    const std::string statedPrec = item.get("Precision", "4");
    if (statedNt != nt) return what + ": NumberType " + statedNt + " but the dataset holds " + nt;
    if (statedPrec != std::to_string(size))
        return what + ": Precision " + statedPrec + " but the dataset holds " +
               std::to_string(size) + "-byte values";
    return "";
}

/// prefix, ten digits, suffix (hand-written: std::regex trips GCC 12's -Wmaybe-uninitialized
/// in the sanitizer build)
bool isNumberedName(const std::string& n, const std::string& prefix, const std::string& suffix) {
    if (n.size() != prefix.size() + 10 + suffix.size() ||
        n.compare(0, prefix.size(), prefix) != 0 ||
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    return std::all_of(n.begin() + static_cast<long>(prefix.size()),
                       n.begin() + static_cast<long>(prefix.size() + 10),
                       [](char c) { return c >= '0' && c <= '9'; });
}

bool isSnapshotName(const std::string& n) {
    return isNumberedName(n, "particles_", ".h5");
}
bool isRestartName(const std::string& n) {
    return isNumberedName(n, "restart_", ".bin");
}

/// Checks particles/particles.xdmf in `pdir`. With `complete`, also that it indexes every
/// snapshot on disk (a finished run); otherwise only that what it names exists and is right.
std::vector<std::string> checkXdmf(const fs::path& pdir, bool complete) {
    std::vector<std::string> errs;
    const fs::path xdmf = pdir / "particles.xdmf";
    if (!fs::is_regular_file(xdmf)) return {"no " + xdmf.string()};
    XmlParser parser(readText(xdmf));
    const auto root = parser.parse();
    if (!root) return {"particles.xdmf is not well-formed: " + parser.error()};
    if (root->name != "Xdmf") return {"root element is <" + root->name + ">, not <Xdmf>"};
    const auto domains = root->children("Domain");
    if (domains.size() != 1) return {"expected one <Domain>"};
    const auto colls = domains[0]->children("Grid");
    if (colls.size() != 1) return {"expected one top-level <Grid>"};
    const XNode& coll = *colls[0];
    if (coll.get("GridType") != "Collection" || coll.get("CollectionType") != "Temporal")
        errs.push_back("top-level Grid is not a Temporal Collection");

    std::set<std::string> indexed;
    double lastTime = -1e300;
    for (const XNode* g : coll.children("Grid")) {
        const std::string gname = g->get("Name", "?");
        if (g->get("GridType", "Uniform") != "Uniform") errs.push_back(gname + ": not Uniform");
        const auto times = g->children("Time");
        if (times.size() != 1) {
            errs.push_back(gname + ": expected one <Time>");
            continue;
        }
        char* end = nullptr;
        const std::string tv = times[0]->get("Value");
        const double t = std::strtod(tv.c_str(), &end);
        if (tv.empty() || *end) {
            errs.push_back(gname + ": bad Time Value '" + tv + "'");
            continue;
        }
        if (!(t > lastTime)) errs.push_back(gname + ": Time " + tv + " does not increase");
        lastTime = t;

        const auto topo = g->children("Topology");
        const auto geo = g->children("Geometry");
        if (topo.size() != 1 || geo.size() != 1) {
            errs.push_back(gname + ": expected one Topology and one Geometry");
            continue;
        }
        const std::string nElem = topo[0]->get("NumberOfElements");
        std::vector<const XNode*> items;
        for (const XNode* d : geo[0]->children("DataItem"))
            items.push_back(d);
        if (items.size() != 1) errs.push_back(gname + ": Geometry should hold one DataItem");
        // the Xdmf3 readers (ParaView's default) make no cells of a Polyvertex without one
        const auto conn = topo[0]->children("DataItem");
        if (conn.size() != 1)
            errs.push_back(gname + ": Topology should hold its connectivity DataItem");
        for (const XNode* d : conn)
            items.push_back(d);
        std::set<std::string> attrNames;
        for (const XNode* a : g->children("Attribute")) {
            if (!attrNames.insert(a->get("Name")).second)
                errs.push_back(gname + ": duplicate Attribute " + a->get("Name"));
            const auto d = a->children("DataItem");
            if (d.size() != 1)
                errs.push_back(gname + ": Attribute " + a->get("Name") + " without one DataItem");
            for (const XNode* x : d)
                items.push_back(x);
        }
        for (const char* need : {"velocity", "radius", "id"})
            if (!attrNames.count(need)) errs.push_back(gname + ": no Attribute " + need);

        std::set<std::string> files;
        for (const XNode* d : items) {
            hsize_t rows = 0;
            const std::string e = checkDataItem(pdir, *d, &rows);
            if (!e.empty()) {
                errs.push_back(gname + ": " + e);
                continue;
            }
            if (std::to_string(rows) != nElem)
                errs.push_back(gname + ": " + trim(d->text) + " has " + std::to_string(rows) +
                               " rows, Topology says " + nElem);
            files.insert(trim(d->text).substr(0, trim(d->text).find(":/")));
        }
        if (files.size() != 1) {
            errs.push_back(gname + ": its DataItems name more than one file");
            continue;
        }
        const std::string file = *files.begin();
        if (!indexed.insert(file).second) errs.push_back(file + " is indexed twice");
        // the Time matches the snapshot's own time attribute
        H5Id f{H5Fopen((pdir / file).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
        double ft = 0;
        if (f < 0 || !readTimeAttr(f, ft))
            errs.push_back(file + ": no time attribute");
        else if (std::abs(ft - t) > 1e-12 * std::max(1.0, std::abs(t)))
            errs.push_back(gname + ": Time " + tv + " but the file says " + std::to_string(ft));
    }
    if (complete) {
        std::set<std::string> onDisk;
        for (const auto& e : fs::directory_iterator(pdir))
            if (isSnapshotName(e.path().filename().string()))
                onDisk.insert(e.path().filename().string());
        if (onDisk != indexed)
            errs.push_back("the XDMF indexes " + std::to_string(indexed.size()) + " snapshots, " +
                           std::to_string(onDisk.size()) + " are on disk");
    }
    return errs;
}

std::string joinErrors(const std::vector<std::string>& errs) {
    std::string s;
    for (std::size_t k = 0; k < errs.size() && k < 20; ++k)
        s += "\n  " + errs[k];
    if (errs.size() > 20) s += "\n  ... (" + std::to_string(errs.size() - 20) + " more)";
    return s;
}

} // namespace

// ---------------------------------------------------------------------------------------------

TEST(XmlParser, AcceptsWellFormedRejectsBroken) {
    XmlParser ok("<?xml version=\"1.0\"?>\n<!DOCTYPE X SYSTEM \"x.dtd\" [<!ENTITY a \"b\">]>\n"
                 "<!-- c --><a x='1' y=\"2\"><b/><c>t&amp;u</c></a>\n");
    const auto r = ok.parse();
    ASSERT_TRUE(r) << ok.error();
    EXPECT_EQ(r->get("y"), "2");
    ASSERT_EQ(r->children("c").size(), 1u);
    EXPECT_EQ(r->children("c")[0]->text, "t&u");
    for (const char* bad : {"<a><b></a></b>", "<a>", "<a x=1/>", "<a x='1' x='2'/>", "<a/><b/>",
                            "<a></b>", "<a x='1'y='2'/>"}) {
        XmlParser p(bad);
        EXPECT_FALSE(p.parse()) << bad;
    }
}

TEST(Outputs, XdmfIndexesEverySnapshotConsistently) {
    quietHdf5();
    const fs::path dir = demtest::freshDir("outputs_xdmf");
    writeText(dir / "dem.yaml", tinyCase("  endTime: 0.01\n", "  particles: {interval: 0.001}\n"
                                                              "  restart: {interval: 0.005}\n"));
    ASSERT_EQ(runDem(dir), 0) << readText(dir / "log.txt");

    const fs::path pdir = dir / "particles";
    std::size_t nFiles = 0;
    for (const auto& e : fs::directory_iterator(pdir)) {
        const std::string n = e.path().filename().string();
        if (!isSnapshotName(n)) continue;
        ++nFiles;
        EXPECT_EQ(checkSnapshotFile(e.path()), "");
    }
    EXPECT_EQ(nFiles, 11u) << "t = 0, 0.001, ..., 0.01";

    const auto errs = checkXdmf(pdir, true);
    EXPECT_TRUE(errs.empty()) << joinErrors(errs);

    // the number of grids is the number of snapshot files
    XmlParser p(readText(pdir / "particles.xdmf"));
    const auto root = p.parse();
    ASSERT_TRUE(root) << p.error();
    const auto grids = root->children("Domain").at(0)->children("Grid").at(0)->children("Grid");
    EXPECT_EQ(grids.size(), nFiles);

    // no temporaries left behind by a clean run
    for (const char* sub : {"particles", "restart"})
        for (const auto& e : fs::directory_iterator(dir / sub))
            EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

namespace {

/// After a kill: every output under its final name is complete; temporaries are dot-names.
std::vector<std::string> checkKilledState(const fs::path& dir) {
    std::vector<std::string> errs;
    const fs::path pdir = dir / "particles", rdir = dir / "restart";
    if (fs::is_directory(pdir)) {
        for (const auto& e : fs::directory_iterator(pdir)) {
            const std::string n = e.path().filename().string();
            if (n[0] == '.' || n == "particles.xdmf") continue;
            if (!isSnapshotName(n)) {
                errs.push_back("particles/" + n +
                               ": unexpected file (a temporary not under a dot-name?)");
                continue;
            }
            const std::string s = checkSnapshotFile(e.path());
            if (!s.empty()) errs.push_back("particles/" + s);
        }
        if (fs::exists(pdir / "particles.xdmf"))
            for (const std::string& s : checkXdmf(pdir, false))
                errs.push_back("particles.xdmf: " + s);
    }
    if (fs::is_directory(rdir)) {
        static const std::string trailer(dem::kRestartMagic, sizeof dem::kRestartMagic);
        for (const auto& e : fs::directory_iterator(rdir)) {
            const std::string n = e.path().filename().string();
            if (n[0] == '.' || n == "latest") continue;
            if (!isRestartName(n)) {
                errs.push_back("restart/" + n + ": unexpected file");
                continue;
            }
            const std::string data = readText(e.path());
            if (data.size() < 32 || data.compare(0, 16, trailer) != 0 ||
                data.compare(data.size() - 16, 16, trailer) != 0)
                errs.push_back("restart/" + n + ": incomplete (" + std::to_string(data.size()) +
                               " bytes, no '" + std::string(dem::kRestartMagic) +
                               "' header and trailer)");
        }
        if (fs::exists(rdir / "latest")) {
            const std::string latest = trim(readText(rdir / "latest"));
            if (!isRestartName(latest))
                errs.push_back("restart/latest holds '" + latest + "', not a restart file name");
            else if (!fs::is_regular_file(rdir / latest))
                errs.push_back("restart/latest names " + latest + ", which does not exist");
        }
    }
    return errs;
}

/// The step a restart file was written at (after its magic and model description).
std::uint64_t restartFileStep(const fs::path& file) {
    const std::string d = readText(file);
    std::uint64_t len = 0, step = 0;
    if (d.size() < 24) return 0;
    std::memcpy(&len, d.data() + 16, 8);
    if (d.size() < 32 + len) return 0;
    std::memcpy(&step, d.data() + 24 + len, 8);
    return step;
}

/// Starts demRun on `dir` with output to `log`; returns the child's pid.
pid_t spawnDem(const fs::path& dir, bool restart, const fs::path& log) {
    std::vector<std::string> args = {DEM_RUN_EXE, dir.string(), "-threads", "1", "-quiet"};
    if (restart) args.push_back("-restart");
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            ::dup2(fd, 1);
            ::dup2(fd, 2);
            ::close(fd);
        }
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    return pid;
}

/// inotify watch on output directories: wait() returns at the first event of the chosen kinds
/// that happened after construction (or after the timeout).
class FileWatch {
  public:
    FileWatch(const std::vector<fs::path>& dirs, std::uint32_t mask)
        : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
        for (const fs::path& d : dirs)
            if (fd_ >= 0 && fs::is_directory(d))
                watches_ += ::inotify_add_watch(fd_, d.c_str(), mask) >= 0;
    }
    ~FileWatch() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileWatch(const FileWatch&) = delete;
    FileWatch& operator=(const FileWatch&) = delete;
    bool wait(int timeoutMs) const {
        if (fd_ < 0 || watches_ == 0) return false;
        pollfd p{fd_, POLLIN, 0};
        return ::poll(&p, 1, timeoutMs) > 0;
    }

  private:
    int fd_;
    int watches_ = 0;
};

} // namespace

TEST(Outputs, KilledRunLeavesNoPartialFiles) {
    quietHdf5();
    const fs::path dir = demtest::freshDir("outputs_kill");
    // a snapshot every 20 steps and a restart every 30, so the run spends much of its time
    // writing; the end time is out of reach of the killed runs (however fast the disk), and is
    // brought near for the last run
    const std::string output = "  particles: {interval: 2.0e-5}\n"
                               "  restart: {interval: 3.0e-5}\n"
                               "  log: {interval: 0}\n";
    writeText(dir / "dem.yaml", tinyCase("  endTime: 1.0\n  timeStep: 1.0e-6\n", output));
    const char* seedEnv = std::getenv("DEM_KILL_SEED");
    const unsigned seed = seedEnv ? static_cast<unsigned>(std::strtoul(seedEnv, nullptr, 10))
                                  : std::random_device{}();
    SCOPED_TRACE("kill times from seed " + std::to_string(seed) + " (set DEM_KILL_SEED to repeat)");
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> delay(50, 400);

    // How each of the 8 runs is killed. Timed: SIGKILL after 50-400 ms. On a file event: after
    // the delay, at the next file created (or any touched) in particles/ or restart/, i.e. inside
    // a write, where a non-atomic write would leave a torn file. On a deletion: watched from the
    // start, at the first file removed in particles/, which in a -restart run is the clean-up of
    // snapshots newer than the restart (the XDMF must not be left naming them).
    enum class Kill { Timed, OnCreate, OnAnyEvent, OnDelete };
    const Kill plan[8] = {Kill::Timed,      Kill::OnCreate, Kill::Timed,    Kill::OnDelete,
                          Kill::OnAnyEvent, Kill::OnCreate, Kill::OnDelete, Kill::OnAnyEvent};
    const char* planName[] = {"timed", "at a file creation", "at a file event", "at a deletion"};
    const std::vector<fs::path> outDirs = {dir / "particles", dir / "restart"};

    int killed = 0;
    for (int k = 0; k < 8; ++k) {
        // continue from the last restart when there is one, so each kill also tests that a
        // restart from a killed run's state works
        const bool restart = fs::exists(dir / "restart" / "latest");
        const fs::path log = dir / ("log_" + std::to_string(k) + ".txt");
        const int ms = delay(rng);
        const Kill how =
            fs::is_directory(outDirs[0]) && fs::is_directory(outDirs[1]) ? plan[k] : Kill::Timed;
        std::unique_ptr<FileWatch> early;
        if (how == Kill::OnDelete)
            early = std::make_unique<FileWatch>(std::vector<fs::path>{outDirs[0]}, IN_DELETE);
        const pid_t pid = spawnDem(dir, restart, log);
        ASSERT_GT(pid, 0);
        if (how == Kill::OnDelete) {
            early->wait(ms); // none to clean up: a timed kill
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
            if (how != Kill::Timed)
                FileWatch(outDirs, how == Kill::OnCreate ? std::uint32_t(IN_CREATE)
                                                         : std::uint32_t(IN_CREATE | IN_MODIFY |
                                                                         IN_MOVED_TO | IN_DELETE))
                    .wait(500);
        }
        ::kill(pid, SIGKILL);
        int st = 0;
        ASSERT_EQ(::waitpid(pid, &st, 0), pid);
        if (WIFSIGNALED(st)) {
            EXPECT_EQ(WTERMSIG(st), SIGKILL);
            ++killed;
        } else {
            // finished before the kill: it must have finished cleanly
            EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0)
                << "run " << k << (restart ? " (-restart)" : "") << " failed (wait status " << st
                << ", exit code " << (WIFEXITED(st) ? WEXITSTATUS(st) : -1) << "):\n"
                << readText(log);
        }
        const auto errs = checkKilledState(dir);
        EXPECT_TRUE(errs.empty()) << "after kill " << k << " (" << planName[int(how)] << ", "
                                  << (how == Kill::OnDelete ? 0 : ms) << " ms)"
                                  << (restart ? " of a -restart run" : "") << ":"
                                  << joinErrors(errs);
        if (!errs.empty()) break;
    }
    EXPECT_GE(killed, 4) << "most runs should have been killed mid-run";
    std::cout << "[          ] " << killed << " of 8 runs killed mid-run\n";

    ASSERT_TRUE(fs::exists(dir / "restart" / "latest")) << "no restart written in 8 runs";
    const std::uint64_t restartStep =
        restartFileStep(dir / "restart" / trim(readText(dir / "restart" / "latest")));
    const std::uint64_t endStep = restartStep + 200;
    writeText(dir / "dem.yaml",
              tinyCase("  endTime: " + std::to_string(endStep * 1e-6) + "\n  timeStep: 1.0e-6\n",
                       output));
    ASSERT_EQ(runDem(dir, "-restart"), 0) << readText(dir / "log.txt");
    const auto errs = checkKilledState(dir);
    EXPECT_TRUE(errs.empty()) << joinErrors(errs);
    const auto xerrs = checkXdmf(dir / "particles", true);
    EXPECT_TRUE(xerrs.empty()) << joinErrors(xerrs);

    // across all the kills and restarts no snapshot went missing: steps 0, 20, 40, ... and the
    // last step
    std::vector<std::uint64_t> steps;
    for (const auto& e : fs::directory_iterator(dir / "particles"))
        if (isSnapshotName(e.path().filename().string()))
            steps.push_back(std::stoull(e.path().filename().string().substr(10, 10)));
    std::sort(steps.begin(), steps.end());
    ASSERT_FALSE(steps.empty());
    std::vector<std::uint64_t> expected;
    for (std::uint64_t k = 0; k <= endStep; k += 20)
        expected.push_back(k);
    if (expected.back() != endStep) expected.push_back(endStep);
    EXPECT_EQ(steps, expected) << "restarted from step " << restartStep;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(Outputs, SnapshotsCarryTheShapeOfEveryParticle) {
    // a turned superquadric and a sphere: halfAxes and exponents as made, and the shape tensor
    // R diag(a, b, c) R^T has the body axes as eigenvectors with the half axes as eigenvalues
    const fs::path dir = demtest::freshDir("snapshot_shape");
    dem::ParticleStore p;
    const dem::Superquadric g = dem::Superquadric::uniform(0.003, 0.002, 0.001, 6.0);
    const dem::Quat q(Eigen::AngleAxisd(0.8, dem::Vec3(1, 2, -1).normalized()));
    p.addSuperquadric(7, 0, g, 2500.0, dem::Vec3(0.1, 0.2, 0.3), q);
    p.addSphere(8, 0, 0.0025, 2500.0, dem::Vec3::Zero());
    dem::SnapshotWriter w(dir);
    w.start(false, 0.0);
    w.write(p, 0.0, 0);
    const fs::path file = dir / w.snapshots().at(0).file;
    H5Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(f, 0);
    auto read = [&](const char* name, std::size_t count) {
        std::vector<double> v(count);
        H5Id ds{H5Dopen2(f, name, H5P_DEFAULT), H5Dclose};
        EXPECT_GE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
        return v;
    };
    const auto axes = read("halfAxes", 6), expo = read("exponents", 4), t = read("shapeTensor", 18);
    EXPECT_EQ(axes, (std::vector<double>{0.003, 0.002, 0.001, 0.0025, 0.0025, 0.0025}));
    EXPECT_EQ(expo, (std::vector<double>{6, 6, 2, 2}));
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> T(t.data());
    for (int k = 0; k < 3; ++k) {
        const dem::Vec3 e = q * dem::Vec3::Unit(k);
        EXPECT_NEAR((T * e - g.halfAxes[k] * e).norm(), 0.0, 1e-15);
    }
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(t.data() + 9);
    EXPECT_NEAR((S - 0.0025 * Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-18);
}

namespace {

/// A dataset read as doubles (HDF5 converts single precision), and its stored value size.
std::vector<double> readAsDouble(const fs::path& file, const char* name, std::size_t* bytes,
                                 int* filters) {
    H5Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    H5Id ds{H5Dopen2(f, name, H5P_DEFAULT), H5Dclose};
    H5Id ty{H5Dget_type(ds), H5Tclose};
    H5Id sp{H5Dget_space(ds), H5Sclose};
    H5Id pl{H5Dget_create_plist(ds), H5Pclose};
    if (bytes) *bytes = H5Tget_size(ty);
    if (filters) *filters = H5Pget_nfilters(pl);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    return v;
}

} // namespace

TEST(Outputs, CompactSnapshotsHoldTheChosenFieldsInSinglePrecisionCompressed) {
    quietHdf5();
    const std::string time = "  endTime: 0.01\n";
    const fs::path full = demtest::freshDir("outputs_full"),
                   compact = demtest::freshDir("outputs_compact");
    writeText(full / "dem.yaml", tinyCase(time, "  particles: {interval: 0.005}\n"));
    writeText(compact / "dem.yaml",
              tinyCase(time, "  particles: {interval: 0.005, precision: single, compression: 4,\n"
                             "              fields: [velocity, id]}\n"
                             "  restart: {interval: 0.005}\n"));
    ASSERT_EQ(runDem(full), 0) << readText(full / "log.txt");
    ASSERT_EQ(runDem(compact), 0) << readText(compact / "log.txt");

    auto snapshotsOf = [](const fs::path& dir) {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir / "particles"))
            if (isSnapshotName(e.path().filename().string()))
                names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    const std::vector<std::string> before = snapshotsOf(compact);
    ASSERT_EQ(before, snapshotsOf(full));
    ASSERT_EQ(before.size(), 3u) << "t = 0, 0.005, 0.01";
    const fs::path a = full / "particles" / before[1], b = compact / "particles" / before[1];
    H5Id f{H5Fopen(b.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    for (const char* kept : {"position", "radius", "velocity", "id", "connectivity"})
        EXPECT_GT(H5Lexists(f, kept, H5P_DEFAULT), 0) << kept;
    for (const char* dropped : {"angularVelocity", "orientation", "force", "type", "halfAxes",
                                "exponents", "shapeTensor"})
        EXPECT_EQ(H5Lexists(f, dropped, H5P_DEFAULT), 0) << dropped;

    // single precision: the double run's values rounded to the nearest float, no more
    std::size_t bytes = 0;
    int filters = 0;
    const auto xa = readAsDouble(a, "position", nullptr, nullptr);
    const auto xb = readAsDouble(b, "position", &bytes, &filters);
    EXPECT_EQ(bytes, 4u);
    EXPECT_EQ(filters, 2) << "shuffle and deflate";
    ASSERT_EQ(xa.size(), xb.size());
    for (std::size_t k = 0; k < xa.size(); ++k)
        ASSERT_EQ(xb[k], static_cast<double>(static_cast<float>(xa[k]))) << k;
    const auto ida = readAsDouble(a, "id", nullptr, nullptr);
    EXPECT_EQ(readAsDouble(b, "id", &bytes, nullptr), ida);
    EXPECT_EQ(bytes, 8u) << "ids stay 64-bit integers";

    // the index states what each file holds, also after a restart that goes back to the defaults
    EXPECT_TRUE(checkXdmf(compact / "particles", true).empty())
        << joinErrors(checkXdmf(compact / "particles", true));
    writeText(compact / "dem.yaml",
              tinyCase("  endTime: 0.02\n", "  particles: {interval: 0.005}\n"));
    ASSERT_EQ(runDem(compact, "-restart"), 0) << readText(compact / "log.txt");
    const auto errs = checkXdmf(compact / "particles", true);
    EXPECT_TRUE(errs.empty()) << joinErrors(errs);
    const std::string xdmf = readText(compact / "particles" / "particles.xdmf");
    for (const std::string& n : snapshotsOf(compact)) {
        const bool old = std::find(before.begin(), before.end(), n) != before.end();
        EXPECT_NE(xdmf.find(n + ":/position"), std::string::npos) << n;
        EXPECT_EQ(xdmf.find(n + ":/force") != std::string::npos, !old) << n;
    }
    EXPECT_GE(snapshotsOf(compact).size(), before.size() + 2) << "0.015 and 0.02 s";
}
