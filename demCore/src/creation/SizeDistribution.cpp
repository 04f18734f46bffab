// The one place that lists the size distributions: add a row here for a new one.
#include "creation/SizeDistribution.hpp"

#include "io/TableChoice.hpp"

#include <string>

namespace dem {

SizeDistribution readFixedSize(const Dict& d);
SizeDistribution readUniformSize(const Dict& d);
SizeDistribution readNormalSize(const Dict& d);
SizeDistribution readLogNormalSize(const Dict& d);
SizeDistribution readRosinRammlerSize(const Dict& d);
SizeDistribution readTableSize(const Dict& d);

const std::vector<SizeDistributionType>& sizeDistributionTable() {
    static const std::vector<SizeDistributionType> table = {
        {"fixed", &readFixedSize},
        {"uniform", &readUniformSize},
        {"normal", &readNormalSize},
        {"logNormal", &readLogNormalSize},
        {"rosinRammler", &readRosinRammlerSize},
        {"table", &readTableSize},
    };
    return table;
}

SizeDistribution SizeDistribution::read(const Dict& d, bool sizes) {
    const SizeDistribution s = chooseRow(d, "distribution", sizeDistributionTable()).read(d);
    if (s.min_ > s.max_) d.fail("max", "max >= min");
    if (sizes && s.max_ > 20.0 * s.min_)
        d.failHere("size ratio max/min above 20 is outside the tested range of the neighbour "
                   "search");
    d.rejectUnknown();
    return s;
}

} // namespace dem
