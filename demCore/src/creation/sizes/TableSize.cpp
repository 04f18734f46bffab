// 'table': a sieve table, {sizes, massFractions}: each size gets the number share that makes its
// mass fraction, sum_k (f_k / d_k^3) normalised.
#include "creation/SizeDistribution.hpp"
#include "io/Dict.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {
class TableSize final : public SizeLaw {
  public:
    TableSize(std::vector<double> sizes, std::vector<double> cumulative)
        : sizes_(std::move(sizes)), cumulative_(std::move(cumulative)) {}
    double sample(std::mt19937_64& rng) const override {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double r = u(rng);
        for (std::size_t k = 0; k < sizes_.size(); ++k)
            if (r <= cumulative_[k]) return sizes_[k];
        return sizes_.back();
    }

  private:
    std::vector<double> sizes_, cumulative_; ///< sizes and cumulative number fraction
};
} // namespace

SizeDistribution readTableSize(const Dict& d) {
    const std::vector<double> sizes = d.getDoubleList("sizes");
    const std::vector<double> massFrac = d.getDoubleList("massFractions");
    if (sizes.empty() || massFrac.size() != sizes.size())
        d.fail("massFractions", "one mass fraction per entry of 'sizes'");
    double sum = 0;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
        if (!(sizes[k] > 0)) d.fail("sizes", "positive diameters");
        if (!(massFrac[k] >= 0)) d.fail("massFractions", "fractions >= 0");
        sum += massFrac[k] / std::pow(sizes[k], 3); // by number
    }
    if (!(sum > 0)) d.fail("massFractions", "at least one positive fraction");
    std::vector<double> cumulative;
    double c = 0;
    for (std::size_t k = 0; k < sizes.size(); ++k) {
        c += massFrac[k] / std::pow(sizes[k], 3) / sum;
        cumulative.push_back(c);
    }
    const double lo = *std::min_element(sizes.begin(), sizes.end());
    const double hi = *std::max_element(sizes.begin(), sizes.end());
    return SizeDistribution(std::make_shared<TableSize>(sizes, std::move(cumulative)), lo, hi);
}

} // namespace dem
