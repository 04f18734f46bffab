// The one place that lists the region kinds: add a row here for a new one.
#include "creation/Region.hpp"

#include "io/TableChoice.hpp"

#include <string>

namespace dem {

Region readBoxRegion(const Dict& d);
Region readCylinderRegion(const Dict& d);

const std::vector<RegionType>& regionTable() {
    static const std::vector<RegionType> table = {
        {"box", &readBoxRegion},
        {"cylinder", &readCylinderRegion},
    };
    return table;
}

Region Region::read(const Dict& d) {
    Region r = chooseRow(d, "type", regionTable()).read(d);
    d.rejectUnknown();
    return r;
}

std::optional<Vec3> Region::randomPoint(double r, std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 10000; ++k) {
        Vec3 x;
        for (int a = 0; a < 3; ++a)
            x[a] = lo_[a] + r + (hi_[a] - lo_[a] - 2 * r) * u(rng);
        if (fits(x, r)) return x;
    }
    return std::nullopt;
}

} // namespace dem
