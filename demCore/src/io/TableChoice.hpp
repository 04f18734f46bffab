// Choosing a row of a run-time selection table by the name a case file gives: every table of
// models (wall types, motions, regions, size distributions, function objects) is a plain
// std::vector of rows with a `name`, and picks its row with this.
#pragma once

#include "io/Dict.hpp"

#include <string>
#include <vector>

namespace dem {

/// The row of `table` named by d's `key`; an unknown name is an error that lists the names of
/// the rows `allowed` accepts (all by default), in the table's order.
template <class Row, class Allowed>
const Row& chooseRow(const Dict& d, const std::string& key, const std::vector<Row>& table,
                     Allowed allowed) {
    std::vector<std::string> names;
    for (const Row& r : table)
        if (allowed(r)) names.push_back(r.name);
    const std::string name = d.getChoice(key, names);
    for (const Row& r : table)
        if (allowed(r) && name == r.name) return r;
    return table.front(); // unreachable: getChoice refused every other name
}

template <class Row>
const Row& chooseRow(const Dict& d, const std::string& key, const std::vector<Row>& table) {
    return chooseRow(d, key, table, [](const Row&) { return true; });
}

} // namespace dem
