// Beetstra, van der Hoef and Kuipers (2007), monodisperse form:
// K = 3 pi mu d eps F(eps, Re_s), Re_s = eps Re.
#include "DragLaw.hpp"

#include <cmath>

namespace demfoam {

namespace {
class BeetstraDrag final : public DragLaw {
  public:
    std::string name() const override { return "Beetstra"; }
    double coefficient(const DragInput& in) const override;
};
} // namespace

double BeetstraDrag::coefficient(const DragInput& in) const {
    const double eps = in.voidFraction, phi = 1.0 - eps;
    const double Re = eps * in.rho * in.slip * in.diameter / in.mu;
    // Beetstra et al. (2007), Eq. 19: the Stokes part (Carman-Kozeny-like and a dilute
    // correction) plus the inertial part, which vanishes at Re = 0
    double f = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
    if (Re > 0.0)
        f += 0.413 * Re / (24.0 * eps * eps) *
             (1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(Re, -0.343)) /
             (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(Re, -0.5 * (1.0 + 4.0 * phi)));
    return stokesCoefficient(in) * eps * f;
}

std::unique_ptr<DragLaw> makeBeetstraDrag() {
    return std::make_unique<BeetstraDrag>();
}

} // namespace demfoam
