// Rotation of an asymmetric rigid body: the free motion over a step, by splitting the kinetic
// energy L1^2/2I1 + L2^2/2I2 + L3^2/2I3 into its three principal-axis parts and solving each
// exactly (a turn about one body axis at constant rate), composed symmetrically as
//
//   3 (dt/2), 2 (dt/2), 1 (dt), 2 (dt/2), 3 (dt/2)
//
// (the free-rotor part of the NO_SQUISH scheme of Miller et al. 2002, J. Chem. Phys. 116, 8649).
// Each part turns the body without changing its world angular momentum, so that is conserved to
// round-off; the scheme is symplectic and time-reversible, so the kinetic energy error stays
// bounded at O((omega dt)^2) instead of drifting. Spheres keep the simpler update of
// core/Rotation.hpp (omega is constant between kicks for them).
#pragma once

#include "core/Types.hpp"

namespace dem {

/// Advances orientation q (body to world) and the body-frame angular momentum Lb of a body with
/// principal moments I (body axes) through torque-free motion over dt.
void freeRotation(Quat& q, Vec3& Lb, const Vec3& I, double dt);

/// Half a kick: the world angular momentum gains h * torque; omega follows at orientation q.
void kickAngularMomentum(const Quat& q, Vec3& omega, const Vec3& I, const Vec3& torque, double h);

/// The free rotation over dt of a body given by its world angular velocity (kept consistent).
void freeRotationOmega(Quat& q, Vec3& omega, const Vec3& I, double dt);

/// One velocity-Verlet rotation step under a torque held constant over it (world frame): half
/// kick of the world angular momentum, free rotation, half kick. Updates q and omega (world).
void rotateRigidBody(Quat& q, Vec3& omega, const Vec3& I, const Vec3& torque, double dt);

/// World angular momentum of a body with orientation q, world angular velocity omega.
inline Vec3 angularMomentum(const Quat& q, const Vec3& omega, const Vec3& I) {
    return q * Vec3(I.cwiseProduct(q.conjugate() * omega));
}

} // namespace dem
