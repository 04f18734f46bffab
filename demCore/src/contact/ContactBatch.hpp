// A batch of sphere contacts in structure-of-arrays form, for laws that evaluate many contacts
// in one pass.
//
// Why: one contact is a chain of dependent square roots and divisions (distance, normal, root of
// the effective mass, the spring's length, the Coulomb cap), so a loop that finishes one contact
// before it starts the next waits on their latency. Laid out lane by lane, the same arithmetic
// runs as independent vector operations over the batch.
//
// The pair loop (sim/PairSweep.hpp) fills the geometry and the springs, the law fills the force;
// the loop then writes springs, forces and torques back. Same conventions as ContactGeometry:
// the normal points from j to i and the force is the force on i.
#pragma once

#include "contact/ContactGeometry.hpp"

#include <cmath>

namespace dem {

/// a > b as a quiet comparison (no floating-point exception on NaN). The batch loops take every
/// operation on every lane and select afterwards; with ordinary comparisons, which may trap,
/// the compiler would not turn those selects into vector code (unless -fno-trapping-math,
/// which OpenFOAM's trapping of exceptions in demFoam rules out for the whole build).
DEM_ALWAYS_INLINE bool quietGreater(double a, double b) {
    return __builtin_isgreater(a, b);
}

struct SphereContactBatch {
    static constexpr unsigned kLanes = 32;
    unsigned n = 0; ///< lanes in use

    // geometry, as ContactGeometry
    alignas(64) double nx[kLanes], ny[kLanes], nz[kLanes];
    alignas(64) double overlap[kLanes];
    alignas(64) double vx[kLanes], vy[kLanes], vz[kLanes]; ///< vRel at the contact point
    alignas(64) double wx[kLanes], wy[kLanes], wz[kLanes]; ///< omega_i - omega_j
    alignas(64) double effRadius[kLanes], effMass[kLanes];
    // the tangential spring: in before the law, out after it
    alignas(64) double sx[kLanes], sy[kLanes], sz[kLanes];
    // results: total force on i, rolling couple on i, energy in the springs
    alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes];
    alignas(64) double tx[kLanes], ty[kLanes], tz[kLanes];
    alignas(64) double elastic[kLanes];
    bool rolling = false; ///< the law set a rolling couple (else tx, ty, tz are not written)
};

/// Lane c of the batch: the normal spring-dashpot clamped at zero (Cleary Eq. 1) and the
/// incremental tangential spring with dashpot and Coulomb cap (Eq. 2), the same steps as
/// normalSpringDashpot + tangentialSpringStep (contact/TangentialSpring.hpp) without their
/// branches, so the compiler can run lanes side by side. Returns the normal force.
///   spring: the normal spring force (kn * overlap for the linear law); cn: the normal dashpot
///   coefficient; elastic: the normal spring's energy; kt, ct: tangential stiffness and damping;
///   mu: friction coefficient; capSpringOnly: the Coulomb limit caps the spring part alone
///   (LIGGGHTS' compatibility setting, CommonContactParams); a template argument, as a run-time
///   flag keeps GCC from vectorising the lanes.
template <bool capSpringOnly = false>
DEM_ALWAYS_INLINE double springDashpotLane(SphereContactBatch& b, unsigned c, double spring,
                                           double cn, double elastic, double kt, double ct,
                                           double mu, double dt) {
    const double nx = b.nx[c], ny = b.ny[c], nz = b.nz[c];
    const double vn = b.vx[c] * nx + b.vy[c] * ny + b.vz[c] * nz; // < 0 while approaching
    const double fn0 = spring - cn * vn;
    const double fn = quietGreater(fn0, 0.0) ? fn0 : 0.0;
    const double tvx = b.vx[c] - vn * nx, tvy = b.vy[c] - vn * ny, tvz = b.vz[c] - vn * nz;

    // the stored spring back in the tangent plane, its length kept
    double sx = b.sx[c], sy = b.sy[c], sz = b.sz[c];
    const double len0sq = sx * sx + sy * sy + sz * sz;
    const double sn = sx * nx + sy * ny + sz * nz;
    sx -= sn * nx;
    sy -= sn * ny;
    sz -= sn * nz;
    const double len1sq = sx * sx + sy * sy + sz * sz;
    // (each square root and division is taken on every lane, with a harmless argument where
    // its result is not used: a conditional one would keep the loop from vectorising)
    const bool keep =
        quietGreater(len1sq, 0.0); // else the spring is zero (or was along n): leave it
    const double scale0 = std::sqrt(len0sq / (keep ? len1sq : 1.0));
    const double scale = keep ? scale0 : 1.0;
    sx = sx * scale + tvx * dt;
    sy = sy * scale + tvy * dt;
    sz = sz * scale + tvz * dt;

    const double ftx = -kt * sx - ct * tvx, fty = -kt * sy - ct * tvy, ftz = -kt * sz - ct * tvz;
    // the part the limit caps: all of it, or (LIGGGHTS) the spring alone
    double cx = ftx, cy = fty, cz = ftz;
    if constexpr (capSpringOnly) cx = -kt * sx, cy = -kt * sy, cz = -kt * sz;
    const double trialSq = cx * cx + cy * cy + cz * cz;
    const double limit = mu * fn;
    const bool slide = quietGreater(trialSq, limit * limit);
    // sliding: onto the Coulomb cone, and the spring alone carries that force
    const double cap0 = limit / std::sqrt(slide ? trialSq : 1.0);
    const bool stiff = quietGreater(kt, 0.0);
    const double toSpring0 = -1.0 / (stiff ? kt : 1.0);
    const double toSpring = stiff ? toSpring0 : 0.0;
    const double cap = slide ? cap0 : 1.0;
    double Fx = ftx * cap, Fy = fty * cap, Fz = ftz * cap;
    if constexpr (capSpringOnly)
        Fx = slide ? cx * cap0 : ftx, Fy = slide ? cy * cap0 : fty, Fz = slide ? cz * cap0 : ftz;
    sx = slide ? Fx * toSpring : sx;
    sy = slide ? Fy * toSpring : sy;
    sz = slide ? Fz * toSpring : sz;

    b.sx[c] = sx;
    b.sy[c] = sy;
    b.sz[c] = sz;
    b.fx[c] = fn * nx + Fx;
    b.fy[c] = fn * ny + Fy;
    b.fz[c] = fn * nz + Fz;
    b.elastic[c] = elastic + 0.5 * kt * (sx * sx + sy * sy + sz * sz);
    return fn;
}

/// Lanes [0, b.n): the constant rolling couple mu_r R* Fn against the relative rolling (as
/// applyRollingResistance); fn[c] is lane c's normal force.
DEM_ALWAYS_INLINE void rollingResistanceLanes(SphereContactBatch& b, const double* fn, double muR) {
    b.rolling = true;
#pragma omp simd
    for (unsigned c = 0; c < b.n; ++c) {
        const double nx = b.nx[c], ny = b.ny[c], nz = b.nz[c];
        const double wn = b.wx[c] * nx + b.wy[c] * ny + b.wz[c] * nz;
        const double rx = b.wx[c] - wn * nx, ry = b.wy[c] - wn * ny, rz = b.wz[c] - wn * nz;
        const double wm = std::sqrt(rx * rx + ry * ry + rz * rz);
        const bool on = quietGreater(fn[c], 0.0) & !__builtin_isless(wm, 1e-12);
        const double k0 = -muR * b.effRadius[c] * fn[c] / (on ? wm : 1.0);
        const double k = on ? k0 : 0.0;
        b.tx[c] = k * rx;
        b.ty[c] = k * ry;
        b.tz[c] = k * rz;
    }
}

} // namespace dem
