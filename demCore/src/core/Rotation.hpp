// Orientation update for a body turning at a constant angular velocity over a step.
#pragma once

#include "core/Types.hpp"

#include <cmath>

namespace dem {

/// q turned by the rotation omega * dt (world frame): exact, dq * q with
/// dq = (cos(a), sin(a) omega/|omega|), a = |omega| dt / 2. For the small angles of a DEM step
/// (a < 0.01) the series of cos and sin/|omega| to a^6 is exact to round-off and needs no square
/// root or trigonometry; the result is put back on the unit sphere to first order, which keeps
/// |q| = 1 to round-off as long as it starts there.
inline Quat rotatedBy(const Quat& q, const Vec3& omega, double dt) {
    const double h = 0.5 * dt;
    const double a2 = omega.squaredNorm() * h * h;
    if (a2 == 0.0) return q;
    double c, sOverW; // cos(a) and sin(a) / |omega|
    if (a2 < 1e-4) {
        // the coefficients as reciprocals: six divisions per particle and step cost more than
        // the rest of the turn (the rounding of the constants is far below the a^8 cut)
        constexpr double k6 = 1.0 / 6.0, k12 = 1.0 / 12.0, k20 = 1.0 / 20.0, k30 = 1.0 / 30.0,
                         k42 = 1.0 / 42.0;
        c = 1.0 - 0.5 * a2 * (1.0 - a2 * k12 * (1.0 - a2 * k30));
        sOverW = h * (1.0 - a2 * k6 * (1.0 - a2 * k20 * (1.0 - a2 * k42)));
    } else {
        const double a = std::sqrt(a2);
        c = std::cos(a);
        sOverW = h * std::sin(a) / a;
    }
    const Quat dq(c, sOverW * omega.x(), sOverW * omega.y(), sOverW * omega.z());
    Quat r = dq * q;
    const double n2 = r.squaredNorm();
    r.coeffs() *= 0.5 * (3.0 - n2); // 1/sqrt(n2) to first order in (n2 - 1)
    return r;
}

} // namespace dem
