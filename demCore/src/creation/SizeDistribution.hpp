// Distributions of diameters (and of the other numbers drawn per particle: shape exponents,
// aspect ratios), sampled by number. Each kind is one file under creation/sizes/, chosen by its
// 'distribution' key through sizeDistributionTable(): a new kind is one new file plus one row in
// SizeDistribution.cpp.
#pragma once

#include <memory>
#include <random>
#include <vector>

namespace dem {

class Dict;

/// What a kind of distribution draws.
class SizeLaw {
  public:
    virtual ~SizeLaw() = default;
    virtual double sample(std::mt19937_64& rng) const = 0;
};

class SizeDistribution {
  public:
    /// law draws values in [min, max]
    SizeDistribution(std::shared_ptr<const SizeLaw> law, double min, double max)
        : law_(std::move(law)), min_(min), max_(max) {}
    /// Reads {distribution: <a name of the table>, ...}. Diameters are held to the neighbour
    /// search's tested size ratio (20); other drawn numbers (shape exponents, aspect ratios) pass
    /// sizes = false.
    static SizeDistribution read(const Dict& d, bool sizes = true);
    /// always this value (sizes/FixedSize.cpp)
    static SizeDistribution fixed(double diameter);
    double sample(std::mt19937_64& rng) const { return law_->sample(rng); }
    double minDiameter() const { return min_; }
    double maxDiameter() const { return max_; }

  private:
    std::shared_ptr<const SizeLaw> law_;
    double min_, max_; ///< truncation
};

/// A kind's reader: its block (keys beside 'distribution'), checked.
using SizeReader = SizeDistribution (*)(const Dict& d);

struct SizeDistributionType {
    const char* name;
    SizeReader read;
};

/// The registry, in the order the error messages list it.
const std::vector<SizeDistributionType>& sizeDistributionTable();

} // namespace dem
