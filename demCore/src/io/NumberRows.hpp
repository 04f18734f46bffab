// Plain numeric text files (particle lists, height grids, motion tables): rows of
// whitespace-separated numbers, '#' starting a comment, blank lines skipped. Each reader checks
// its own columns; this reads the numbers once, with the line of each row for its messages.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dem {

struct NumberRow {
    int line = 0; ///< 1-based line in the file
    std::vector<double> values;
};

/// Reads every non-empty row. Throws CaseError "FILE: cannot open the <what>" or
/// "FILE:LINE: expected <expected>, got 'TOKEN'" for a token that is not a finite number.
std::vector<NumberRow> readNumberRows(const std::filesystem::path& file, const std::string& what,
                                      const std::string& expected);

/// "FILE:LINE: " for messages about a row.
std::string rowWhere(const std::filesystem::path& file, const NumberRow& row);

} // namespace dem
