// One part of the free rotation of an asymmetric body (particles/RigidRotation.hpp): the exact
// flow of the energy term L_k^2 / 2 I_k over h. The body turns about its own axis k at rate
// L_k / I_k; seen from the body, the other two components of L turn the opposite way. Shared by
// the scalar step (RigidRotation.cpp) and the vector lanes (RotationLanes.cpp).
#pragma once

#include "core/Types.hpp"

namespace dem {

/// sin and cos of |x| < 0.1 by their Taylor series to x^9 and x^10: what is left is below 1e-17
/// relative there. Per-step turns are that small, and this is much cheaper than the library's.
DEM_ALWAYS_INLINE void sinCosSmall(double x, double& s, double& c) {
    const double x2 = x * x;
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)))));
    c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24 +
                                 x2 * (-1.0 / 720 + x2 * (1.0 / 40320 - x2 * (1.0 / 3628800)))));
}

/// q: orientation (w, x, y, z), body to world; L: body-frame angular momentum; invI: inverse
/// principal moments. sinCos(x, s, c) gives sin and cos of the half angle. (k is a template
/// argument so that the product with the turn, which has one axis component, compiles to its
/// few non-zero terms.)
template <int k, class SinCos>
DEM_ALWAYS_INLINE void turnAboutBodyAxis(double q[4], double L[3], const double invI[3], double h,
                                         SinCos sinCos) {
    constexpr int u = (k + 1) % 3, v = (k + 2) % 3;
    double sh, ch; // of the half angle, which the quaternion needs; the full one follows
    sinCos(0.5 * h * L[k] * invI[k], sh, ch);
    const double c = 1.0 - 2.0 * sh * sh, s = 2.0 * sh * ch;
    const double lu = L[u], lv = L[v];
    L[u] = c * lu + s * lv;
    L[v] = -s * lu + c * lv;
    // q * (ch, sh e_k) = (w ch - sh q_k, ch q_vec + sh (w e_k + q_vec x e_k))
    const double w = q[0], qk = q[1 + k], qu = q[1 + u], qv = q[1 + v];
    q[0] = w * ch - sh * qk;
    q[1 + k] = ch * qk + sh * w;
    q[1 + u] = ch * qu + sh * qv; // (q_vec x e_k)_u = q_v
    q[1 + v] = ch * qv - sh * qu; // (q_vec x e_k)_v = -q_u
}

/// The five parts composed symmetrically, 3 (dt/2), 2 (dt/2), 1 (dt), 2 (dt/2), 3 (dt/2).
template <class SinCos>
DEM_ALWAYS_INLINE void turnFreely(double q[4], double L[3], const double invI[3], double dt,
                                  SinCos sinCos) {
    const double h = 0.5 * dt;
    turnAboutBodyAxis<2>(q, L, invI, h, sinCos);
    turnAboutBodyAxis<1>(q, L, invI, h, sinCos);
    turnAboutBodyAxis<0>(q, L, invI, dt, sinCos);
    turnAboutBodyAxis<1>(q, L, invI, h, sinCos);
    turnAboutBodyAxis<2>(q, L, invI, h, sinCos);
}

} // namespace dem
