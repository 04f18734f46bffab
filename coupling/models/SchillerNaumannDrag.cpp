#include "DragLaws.hpp"

#include <cmath>

namespace demfoam {

double SchillerNaumannDrag::coefficient(const DragInput& in) const {
    const double Re = in.rho * in.slip * in.diameter / in.mu;
    // Re -> 0: Cd Re -> 24, so K -> 3 pi mu d (no division by a zero slip)
    if (Re < 1e-12) return stokesCoefficient(in);
    return M_PI / 8.0 * in.diameter * in.diameter * in.rho * schillerNaumannCd(Re) * in.slip;
}

} // namespace demfoam
