// 'uniform': diameters uniform by number in [min, max].
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"

namespace dem {

namespace {
class UniformSize final : public SizeLaw {
  public:
    UniformSize(double lo, double hi) : lo_(lo), hi_(hi) {}
    double sample(std::mt19937_64& rng) const override {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        return lo_ + (hi_ - lo_) * u(rng);
    }

  private:
    double lo_, hi_;
};
} // namespace

SizeDistribution readUniformSize(const Dict& d) {
    const double lo = d.getPositive("min");
    const double hi = d.getPositive("max");
    return SizeDistribution(std::make_shared<UniformSize>(lo, hi), lo, hi);
}

} // namespace dem
