// Wear laws of the `wear` function (docs/models/wear.md): the volume a wall loses to
//   abrasion (Archard 1953): dV = k F_n ds, the normal load times the distance slid over the
//     surface, k = K / H (a dimensionless wear coefficient over the hardness, m^3/(N m));
//   impact (Finnie 1960, ductile cutting): dV = k m v^2 f(a) per impact of mass m at speed v
//     and angle a to the surface, f(a) = sin 2a - 3 sin^2 a for tan a <= 1/3 (the particle cuts
//     and leaves), (cos^2 a) / 3 above (it stops in the surface); k in m^3/J;
//   impact (Oka et al. 2005, Wear 259:95): the mass lost per mass of impacting particles
//     E(a) = E90 (v / vRef)^k2 (d / dRef)^k3 (sin a)^n1 (1 + Hv (1 - sin a))^n2,
//     dV = E m / rho_wall (Hv the wall's Vickers hardness in GPa).
#pragma once

#include <cmath>

namespace dem {

/// Finnie's angle function for K = 2: the branches meet at tan a = 1/3 (18.4 deg, f = 0.3);
/// the most wear is at 16.8 deg (f = 0.303), and normal impact gives a third of it.
inline double finnieAngleFunction(double a) {
    const double s = std::sin(a), c = std::cos(a);
    if (std::tan(a) <= 1.0 / 3.0) return 2.0 * s * c - 3.0 * s * s;
    return c * c / 3.0;
}

struct OkaWear {
    double e90 = 0.0;                   ///< kg/kg at normal impact, vRef and dRef
    double vRef = 104.0, dRef = 326e-6; ///< m/s, m (Oka's reference conditions)
    double k2 = 2.3, k3 = 0.19;         ///< speed and size exponents
    double n1 = 0.8, n2 = 1.3;          ///< angle exponents (material)
    double hardness = 1.0;              ///< Hv, GPa
    double wallDensity = 7800.0;        ///< kg/m^3
    double angleFunction(double a) const {
        const double s = std::sin(a);
        return std::pow(s, n1) * std::pow(1.0 + hardness * (1.0 - s), n2);
    }
    /// volume (m^3) worn by one impact of a particle of mass m, diameter d, at v and a
    double volume(double m, double d, double v, double a) const {
        return e90 * std::pow(v / vRef, k2) * std::pow(d / dRef, k3) * angleFunction(a) * m /
               wallDensity;
    }
};

} // namespace dem
