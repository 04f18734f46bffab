// centre: a particle's whole volume in the cell holding its centre. The cheapest, but the void
// fraction jumps as a centre crosses a face.
#include "VoidFractionModel.hpp"

namespace demfoam {

namespace {
class CentreVoidFraction final : public VoidFractionModel {
  public:
    std::string name() const override { return "centre"; }
    int samplesPerDiameter() const override { return kCentreOnly; }
};
} // namespace

std::unique_ptr<VoidFractionModel> makeCentreVoidFraction(const ModelCoefficients&) {
    return std::make_unique<CentreVoidFraction>();
}

} // namespace demfoam
