// A run-time selection table: a model family's keywords, each with the factory that builds its
// model, in one table file per family (DragLawTable.cpp, VoidFractionTable.cpp). A model is its
// own file, which defines its factory, plus one row in the table; the names an unknown keyword
// is told come from the rows themselves, so they cannot go stale.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace demfoam {

template <class Factory> using ModelTable = std::vector<std::pair<std::string, Factory>>;

/// The table's names in its order, comma-separated.
template <class Factory> std::string modelNames(const ModelTable<Factory>& table) {
    std::string names;
    for (const auto& row : table)
        names += (names.empty() ? "" : ", ") + row.first;
    return names;
}

/// The factory of `name`; throws std::invalid_argument("unknown <what> '<name>'; expected one
/// of: <the table's names>") if the table has none.
template <class Factory>
Factory findModel(const ModelTable<Factory>& table, const std::string& name,
                  const std::string& what) {
    for (const auto& [n, make] : table)
        if (n == name) return make;
    throw std::invalid_argument("unknown " + what + " '" + name +
                                "'; expected one of: " + modelNames(table));
}

} // namespace demfoam
