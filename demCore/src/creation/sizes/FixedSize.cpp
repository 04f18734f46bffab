// 'fixed': every particle the same, {value}.
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"

namespace dem {

namespace {
class FixedSize final : public SizeLaw {
  public:
    explicit FixedSize(double d) : d_(d) {}
    double sample(std::mt19937_64& /*rng*/) const override { return d_; }

  private:
    double d_;
};
} // namespace

SizeDistribution SizeDistribution::fixed(double diameter) {
    return SizeDistribution(std::make_shared<FixedSize>(diameter), diameter, diameter);
}

SizeDistribution readFixedSize(const Dict& d) {
    return SizeDistribution::fixed(d.getPositive("value"));
}

} // namespace dem
