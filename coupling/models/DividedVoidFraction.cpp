// divided (the default): the points of a lattice with `samplesPerDiameter` (default 3) points
// across the particle that lie in its true shape, each an equal share of its volume whose cube
// spills across cell faces, so that the mapped volume moves smoothly as a particle crosses one.
#include "VoidFractionModel.hpp"

#include <stdexcept>

namespace demfoam {

namespace {
class DividedVoidFraction final : public VoidFractionModel {
  public:
    explicit DividedVoidFraction(const ModelCoefficients& c)
        : samples_(c.integer("samplesPerDiameter", 3)) {
        if (samples_ < 1)
            throw std::invalid_argument("samplesPerDiameter: expected >= 1, got " +
                                        std::to_string(samples_));
    }
    std::string name() const override { return "divided"; }
    int samplesPerDiameter() const override { return static_cast<int>(samples_); }

  private:
    long samples_;
};
} // namespace

std::unique_ptr<VoidFractionModel> makeDividedVoidFraction(const ModelCoefficients& c) {
    return std::make_unique<DividedVoidFraction>(c);
}

} // namespace demfoam
