// Gidaspow (1994): Ergun below eps = 0.8, Wen and Yu above; beta per unit volume of mixture,
// K = beta V_p / (1 - eps).
#include "DragLaw.hpp"

#include <cmath>

namespace demfoam {

namespace {
class GidaspowDrag final : public DragLaw {
  public:
    std::string name() const override { return "Gidaspow"; }
    double coefficient(const DragInput& in) const override;
};
} // namespace

double GidaspowDrag::coefficient(const DragInput& in) const {
    const double eps = in.voidFraction, phi = 1.0 - eps, d = in.diameter;
    const double volume = M_PI / 6.0 * d * d * d;
    if (eps < 0.8) {
        // Ergun: beta = 150 phi^2 mu / (eps d^2) + 1.75 phi rho |u - v| / d; K = beta V / phi
        return (150.0 * phi * in.mu / (eps * d * d) + 1.75 * in.rho * in.slip / d) * volume;
    }
    // Wen and Yu: beta = 3/4 Cd(eps Re) eps phi rho |u - v| / d eps^-2.65; K = beta V / phi,
    // written with Cd Re so that zero slip gives the Stokes-like limit
    const double Re = eps * in.rho * in.slip * d / in.mu;
    const double cdRe = Re < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(Re, 0.687)) : 0.44 * Re;
    // Cd |u - v| = (Cd Re) mu / (eps rho d)
    return 0.75 * cdRe * in.mu / (eps * in.rho * d) * eps * in.rho / d * std::pow(eps, -2.65) *
           volume;
}

std::unique_ptr<DragLaw> makeGidaspowDrag() {
    return std::make_unique<GidaspowDrag>();
}

} // namespace demfoam
