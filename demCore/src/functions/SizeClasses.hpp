// Size classes of the analyses that report by size (flow rates, partition curves, breakage):
// ascending diameters cut the sizes into classes. With edges e0 < e1 < ... < e(n-1), class 0
// holds d < e0, class k holds e(k-1) <= d < e(k), class n holds d >= e(n-1); no edges, one class.
#pragma once

#include <string>
#include <vector>

namespace dem {

class Dict;

struct SizeClasses {
    std::vector<double> edges; ///< m, ascending

    /// Reads the list at `key` (diameters in m, positive and ascending); none: one class.
    static SizeClasses read(const Dict& d, const std::string& key);
    int count() const { return static_cast<int>(edges.size()) + 1; }
    int classOf(double diameter) const;
    /// How output files name class k: "all", "lt0.004", "0.004-0.006", "ge0.01".
    std::string label(int k) const;
    /// A representative diameter of class k (m): the geometric mean of its edges (an open
    /// class: its one edge).
    double middle(int k) const;
};

} // namespace dem
