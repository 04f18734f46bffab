#include "functions/SizeClasses.hpp"

#include "io/Dict.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem {

SizeClasses SizeClasses::read(const Dict& d, const std::string& key) {
    SizeClasses c;
    if (!d.has(key)) return c;
    c.edges = d.getDoubleList(key);
    for (std::size_t k = 0; k < c.edges.size(); ++k)
        if (!(c.edges[k] > 0.0) || (k > 0 && !(c.edges[k] > c.edges[k - 1])))
            d.fail(key, "a list of diameters in m, positive and ascending");
    return c;
}

int SizeClasses::classOf(double diameter) const {
    return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), diameter) - edges.begin());
}

std::string SizeClasses::label(int k) const {
    std::ostringstream s;
    s.precision(6);
    if (edges.empty()) return "all";
    if (k == 0)
        s << "lt" << edges[0];
    else if (k == count() - 1)
        s << "ge" << edges.back();
    else
        s << edges[static_cast<std::size_t>(k - 1)] << "-" << edges[static_cast<std::size_t>(k)];
    return s.str();
}

double SizeClasses::middle(int k) const {
    if (edges.empty()) return 0.0;
    if (k == 0) return edges[0];
    if (k == count() - 1) return edges.back();
    return std::sqrt(edges[static_cast<std::size_t>(k - 1)] * edges[static_cast<std::size_t>(k)]);
}

} // namespace dem
