// 'normal': diameters normal by number with the given mean and standard deviation, truncated to
// [min, max] by rejection.
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <algorithm>

namespace dem {

namespace {
class NormalSize final : public SizeLaw {
  public:
    NormalSize(double mean, double sd, double lo, double hi)
        : mean_(mean), sd_(sd), lo_(lo), hi_(hi) {}
    double sample(std::mt19937_64& rng) const override {
        // a fresh distribution per draw: it keeps no spare value between particles
        std::normal_distribution<double> nn(mean_, sd_);
        for (int k = 0; k < 100000; ++k) {
            const double d = nn(rng);
            if (d >= lo_ && d <= hi_) return d;
        }
        return std::clamp(mean_, lo_, hi_);
    }

  private:
    double mean_, sd_, lo_, hi_;
};
} // namespace

SizeDistribution readNormalSize(const Dict& d) {
    const double mean = d.getPositive("mean");
    const double sd = d.getPositive("std");
    const double lo = d.getPositive("min");
    const double hi = d.getPositive("max");
    // drawn until one falls in [min, max]: next to no probability there would never end
    const double inside = 0.5 * (std::erf((hi - mean) / (std::sqrt(2.0) * sd)) -
                                 std::erf((lo - mean) / (std::sqrt(2.0) * sd)));
    if (lo < hi && !(inside >= 1e-3))
        d.fail("mean", "a mean and std that put some of the sizes between min and max (" +
                           shortNumber(100 * inside) + " % of them lie there; sizes in metres)");
    return SizeDistribution(std::make_shared<NormalSize>(mean, sd, lo, hi), lo, hi);
}

} // namespace dem
