// The JK drop-weight breakage model (Napier-Munn et al. 1996, Mineral Comminution Circuits,
// ch. 4): a particle struck with specific energy Ecs (kWh/t) breaks so that t10 per cent of its
// mass passes one tenth of its size,
//   t10 = A (1 - exp(-b Ecs)),
// with the ore's A (%, the most t10 can reach) and b (t/kWh) from drop-weight tests. A
// collision's energy is shared between its two particles as two springs in series share it:
// each takes the other's compliance share, E_i = E (1/E*_i) / (1/E*_i + 1/E*_j), with
// E*_k = Y_k / (1 - nu_k^2) (Young's modulus Y, Poisson ratio nu); equal halves where a modulus
// is not given (the linear laws). With a wall the particle takes it all.
#pragma once

#include <cmath>

namespace dem {

/// J/kg in one kWh/t
constexpr double kJoulePerKgPerKWhPerTonne = 3600.0;

struct JkBreakage {
    double A = 50.0; ///< %
    double b = 1.0;  ///< t/kWh
    /// t10 (%) of a particle given specific energy ecs (kWh/t)
    double t10(double ecs) const { return A * (1.0 - std::exp(-b * ecs)); }
};

/// The share of a collision's energy particle i takes, from the two materials' plane-strain
/// moduli Y/(1 - nu^2) (0: not given, equal halves).
inline double energyShare(double modulusI, double modulusJ) {
    if (!(modulusI > 0.0) || !(modulusJ > 0.0)) return 0.5;
    return (1.0 / modulusI) / (1.0 / modulusI + 1.0 / modulusJ);
}

} // namespace dem
