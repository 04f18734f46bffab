// smoothed: divided, then the solid fraction diffused over `smoothingLength` (required, m), for
// particles as large as their cells or larger. demFoam does the diffusion (OpenFOAM's laplacian,
// coupling/demFoam/VoidFractionFields.C).
#include "VoidFractionModel.hpp"

#include <sstream>
#include <stdexcept>

namespace demfoam {

std::unique_ptr<VoidFractionModel> makeDividedVoidFraction(const ModelCoefficients&);

namespace {
class SmoothedVoidFraction final : public VoidFractionModel {
  public:
    // divided's sampling, read and checked by divided itself
    explicit SmoothedVoidFraction(const ModelCoefficients& c)
        : divided_(makeDividedVoidFraction(c)), length_(c.number("smoothingLength")) {
        if (!(length_ > 0)) {
            std::ostringstream what;
            what << "smoothingLength: expected > 0 (m), got " << length_;
            throw std::invalid_argument(what.str());
        }
    }
    std::string name() const override { return "smoothed"; }
    int samplesPerDiameter() const override { return divided_->samplesPerDiameter(); }
    double smoothingLength() const override { return length_; }

  private:
    std::unique_ptr<VoidFractionModel> divided_;
    double length_;
};
} // namespace

std::unique_ptr<VoidFractionModel> makeSmoothedVoidFraction(const ModelCoefficients& c) {
    return std::make_unique<SmoothedVoidFraction>(c);
}

} // namespace demfoam
