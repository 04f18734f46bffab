// Koch and Hill (2001), from lattice-Boltzmann simulations of random arrays:
// K = 3 pi mu d eps^2 (F0(phi) + F3(phi) Re_KH / 2), Re_KH = eps Re / 2, phi = 1 - eps.
#include "DragLaw.hpp"

#include <cmath>

namespace demfoam {

namespace {
class KochHillDrag final : public DragLaw {
  public:
    std::string name() const override { return "KochHill"; }
    double coefficient(const DragInput& in) const override;
};
} // namespace

double KochHillDrag::coefficient(const DragInput& in) const {
    const double eps = in.voidFraction, phi = 1.0 - eps;
    // F0: the Stokes-flow drag of a random array relative to a lone sphere's; F3: its inertial
    // growth (Koch and Hill 2001, Eqs. as fitted for phi < 0.4 and above)
    double f0;
    if (phi < 0.4) {
        const double lnPhi = phi > 0.0 ? phi * std::log(phi) : 0.0;
        f0 = (1.0 + 3.0 * std::sqrt(phi / 2.0) + 135.0 / 64.0 * lnPhi + 16.14 * phi) /
             (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
    } else {
        f0 = 10.0 * phi / (eps * eps * eps);
    }
    const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
    const double reKH = 0.5 * eps * in.rho * in.slip * in.diameter / in.mu;
    return stokesCoefficient(in) * eps * eps * (f0 + 0.5 * f3 * reKH);
}

std::unique_ptr<DragLaw> makeKochHillDrag() {
    return std::make_unique<KochHillDrag>();
}

} // namespace demfoam
