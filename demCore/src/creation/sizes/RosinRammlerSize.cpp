// 'rosinRammler': the mass distribution F(d) = 1 - exp(-(d/d63)^n) of crushed ore, d63 the size
// below which 63.2 % of the mass lies and n the spread, truncated to [min, max]; sampled by mass
// and turned into a number distribution by rejection with weight (min/d)^3.
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"

#include <cmath>

namespace dem {

namespace {
class RosinRammlerSize final : public SizeLaw {
  public:
    RosinRammlerSize(double d63, double spread, double lo, double hi)
        : d63_(d63), n_(spread), lo_(lo), hi_(hi) {}
    double sample(std::mt19937_64& rng) const override {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int k = 0; k < 1000000; ++k) {
            const double d = d63_ * std::pow(-std::log(1.0 - u(rng)), 1.0 / n_);
            if (d < lo_ || d > hi_) continue;
            if (u(rng) <= std::pow(lo_ / d, 3)) return d;
        }
        return lo_;
    }

  private:
    double d63_, n_, lo_, hi_;
};
} // namespace

SizeDistribution readRosinRammlerSize(const Dict& d) {
    const double d63 = d.getPositive("d63");
    const double spread = d.getPositive("spread");
    const double lo = d.getPositive("min");
    const double hi = d.getPositive("max");
    // the draws are rejected outside [min, max]: with next to no mass there they would never
    // end (d63 4010 instead of 0.010 m took the fuzzer's 10 s and a user's run for ever)
    const double inside =
        std::exp(-std::pow(lo / d63, spread)) - std::exp(-std::pow(hi / d63, spread));
    if (lo < hi && !(inside >= 1e-3))
        d.fail("d63", "a d63 and spread that put some mass between min and max (" +
                          shortNumber(100 * inside) + " % of it lies there; sizes in metres)");
    return SizeDistribution(std::make_shared<RosinRammlerSize>(d63, spread, lo, hi), lo, hi);
}

} // namespace dem
