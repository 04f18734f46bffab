// What several drag laws share.
#include "DragLaw.hpp"

#include <cmath>

namespace demfoam {

double schillerNaumannCd(double Re) {
    if (Re >= 1000.0) return 0.44;
    return 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687));
}

double stokesCoefficient(const DragInput& in) {
    return 3.0 * M_PI * in.mu * in.diameter;
}

} // namespace demfoam
