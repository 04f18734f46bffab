#include "DragLaws.hpp"

#include <algorithm>
#include <cmath>

namespace demfoam {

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

} // namespace demfoam
