// Di Felice (1994): K = pi/8 d^2 rho Cd eps^(2 - chi) |u - v|, Cd = (0.63 + 4.8 / sqrt(Re_s))^2,
// Re_s = eps Re, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2 / 2).
#include "DragLaw.hpp"

#include <algorithm>
#include <cmath>

namespace demfoam {

namespace {
class DiFeliceDrag final : public DragLaw {
  public:
    std::string name() const override { return "DiFelice"; }
    double coefficient(const DragInput& in) const override;
};
} // namespace

double DiFeliceDrag::coefficient(const DragInput& in) const {
    const double eps = in.voidFraction;
    // the law is singular at zero slip (Cd ~ 1/Re, times the slip): take its limit there from a
    // tiny Re, where chi and Cd Re are smooth
    const double Re = std::max(eps * in.rho * in.slip * in.diameter / in.mu, 1e-10);
    const double slip = Re * in.mu / (eps * in.rho * in.diameter);
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
    const double x = 1.5 - std::log10(Re);
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * x * x);
    return M_PI / 8.0 * in.diameter * in.diameter * in.rho * cd * std::pow(eps, 2.0 - chi) * slip;
}

std::unique_ptr<DragLaw> makeDiFeliceDrag() {
    return std::make_unique<DiFeliceDrag>();
}

} // namespace demfoam
