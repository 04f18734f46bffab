#include "io/NumberRows.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace dem {

std::vector<NumberRow> readNumberRows(const std::filesystem::path& file, const std::string& what,
                                      const std::string& expected) {
    std::ifstream in(file);
    if (!in) throw CaseError(file.string() + ": cannot open the " + what);
    std::vector<NumberRow> rows;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
        std::istringstream ls(line);
        NumberRow row{lineNo, {}};
        std::string tok;
        while (ls >> tok) {
            char* end = nullptr;
            const double v = std::strtod(tok.c_str(), &end);
            if (end == tok.c_str() || *end != '\0' || !std::isfinite(v))
                throw CaseError(rowWhere(file, row) + "expected " + expected + ", got '" + tok +
                                "'");
            row.values.push_back(v);
        }
        if (!row.values.empty()) rows.push_back(std::move(row));
    }
    return rows;
}

std::string rowWhere(const std::filesystem::path& file, const NumberRow& row) {
    return file.string() + ":" + std::to_string(row.line) + ": ";
}

} // namespace dem
