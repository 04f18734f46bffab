// The incremental tangential spring with dashpot and Coulomb cap, shared by the laws (Cleary
// Eq. 2), and the clamped normal spring-dashpot (Eq. 1). Free functions so each law composes
// them instead of copying them; inline because they run once per contact per step.
#pragma once

#include "contact/ContactGeometry.hpp"
#include "contact/ContactLaw.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

/// Updates h.tangentialSpring for this step and adds the tangential force to f.
///   kt: spring stiffness now; ct: dashpot coefficient; fnLimit: mu * Fn; capSpringOnly: the
///   limit caps the spring part alone (LIGGGHTS), not spring and dashpot together.
/// Spring energy 1/2 kt |xi|^2 is added to f.elasticEnergy.
DEM_ALWAYS_INLINE void tangentialSpringStep(const ContactGeometry& g, double kt, double ct,
                                            double fnLimit, double dt, ContactHistory& h,
                                            ContactForce& f, bool capSpringOnly = false) {
    const Vec3& n = g.normal;
    const Vec3 vt = g.vRel - g.vRel.dot(n) * n;

    // Keep the stored spring in the current tangent plane: the contact frame turns as the
    // bodies roll. Projecting alone would shrink it; restore its length (one square root).
    Vec3& xi = h.tangentialSpring;
    const double len0sq = xi.squaredNorm();
    if (len0sq > 0.0) {
        xi -= xi.dot(n) * n;
        const double len1sq = xi.squaredNorm();
        if (len1sq > 0.0) xi *= std::sqrt(len0sq / len1sq);
    }
    const double springEnergyBefore = 0.5 * kt * len0sq;

    xi += vt * dt;
    const Vec3 spring = -kt * xi;
    const Vec3 damp = -ct * vt;
    const Vec3 trial = spring + damp;
    // the part the limit caps: all of it, or (LIGGGHTS) the spring alone
    const Vec3& capped = capSpringOnly ? spring : trial;
    const double trialSq = capped.squaredNorm();

    if (trialSq > fnLimit * fnLimit) {
        // Sliding: the force sits on the Coulomb cone and the spring is reset so that it alone
        // carries that force; all tangential work is then friction. (trialSq > 0 here.)
        const Vec3 ft = capped * (fnLimit / std::sqrt(trialSq));
        xi = kt > 0.0 ? Vec3(ft * (-1.0 / kt)) : Vec3::Zero();
        // While sliding, friction work not stored in the spring is dissipated; the work itself
        // is booked by the driver, the change of stored spring energy here.
        f.slipDissipation = springEnergyBefore - 0.5 * kt * xi.squaredNorm();
        f.force += ft;
        f.friction = ft;
        f.sliding = true;
    } else {
        f.force += trial;
        f.tangentialDamping = damp;
    }
    f.elasticEnergy += 0.5 * kt * xi.squaredNorm();
}

/// Normal force = spring + dashpot, clamped at zero (Cleary Eq. 1). While clamped the dashpot
/// part is minus the spring, so its booked work is the spring energy lost as the overlap recedes.
/// `elastic` is the spring energy at the current overlap.
DEM_ALWAYS_INLINE void normalSpringDashpot(double spring, double dashpot, double elastic,
                                           const ContactGeometry& g, ContactForce& f) {
    const double fn = std::max(0.0, spring + dashpot);
    f.normalDamping = (fn - spring) * g.normal;
    f.normalForce = fn;
    f.force = fn * g.normal;
    f.elasticEnergy = elastic;
}

/// Applies the rolling-resistance slot: a constant couple mu_r R* Fn opposing the relative
/// rolling (about axes in the tangent plane; twisting is left alone). Off when mu_r = 0.
DEM_ALWAYS_INLINE void applyRollingResistance(const CommonContactParams& p,
                                              const ContactGeometry& g, ContactForce& f) {
    if (p.rollingFriction <= 0.0 || f.normalForce <= 0.0) return;
    const Vec3 w = g.omegaRel - g.omegaRel.dot(g.normal) * g.normal;
    const double wm = w.norm();
    if (wm < 1e-12) return;
    f.rollingTorque += -p.rollingFriction * g.effRadius * f.normalForce * (w / wm);
}

} // namespace dem
