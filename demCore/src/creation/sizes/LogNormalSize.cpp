// 'logNormal': diameters log-normal by number whose mean and standard deviation are those of
// the diameter itself (not of its logarithm), truncated to [min, max] by rejection.
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {
class LogNormalSize final : public SizeLaw {
  public:
    LogNormalSize(double mean, double sd, double lo, double hi)
        : mean_(mean), sd_(sd), lo_(lo), hi_(hi) {}
    double sample(std::mt19937_64& rng) const override {
        const double sigma2 = std::log(1.0 + sd_ * sd_ / (mean_ * mean_));
        // a fresh distribution per draw: it keeps no spare value between particles
        std::lognormal_distribution<double> ln(std::log(mean_) - 0.5 * sigma2, std::sqrt(sigma2));
        for (int k = 0; k < 100000; ++k) {
            const double d = ln(rng);
            if (d >= lo_ && d <= hi_) return d;
        }
        return std::clamp(mean_, lo_, hi_);
    }

  private:
    double mean_, sd_, lo_, hi_;
};
} // namespace

SizeDistribution readLogNormalSize(const Dict& d) {
    const double mean = d.getPositive("mean");
    const double sd = d.getPositive("std");
    const double lo = d.getPositive("min");
    const double hi = d.getPositive("max");
    // drawn until one falls in [min, max]: next to no probability there would never end
    const double s2 = std::log(1.0 + sd * sd / (mean * mean)), mu = std::log(mean) - 0.5 * s2;
    const double inside = 0.5 * (std::erf((std::log(hi) - mu) / std::sqrt(2.0 * s2)) -
                                 std::erf((std::log(lo) - mu) / std::sqrt(2.0 * s2)));
    if (lo < hi && !(inside >= 1e-3))
        d.fail("mean", "a mean and std that put some of the sizes between min and max (" +
                           shortNumber(100 * inside) + " % of them lie there; sizes in metres)");
    return SizeDistribution(std::make_shared<LogNormalSize>(mean, sd, lo, hi), lo, hi);
}

} // namespace dem
