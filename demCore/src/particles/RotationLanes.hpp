// The rigid-body rotation of many asymmetric bodies at once, in vector lanes.
//
// A free rotation over a step (RigidRotation.hpp) is five turns about body axes in a row, each
// waiting on the last: one body at a time, the step is a long chain of dependent operations.
// Bodies are independent, so here they are laid out as structure-of-arrays and turned lane by
// lane in loops the compiler vectorises. The per-step turns of a DEM step are tiny, where a
// short series gives sin and cos to round-off; a lane whose body turns faster (a turn above 0.1
// rad) is done again by the scalar code, with the library's sin and cos.
//
// RigidRotation.cpp's scalar functions run the same per-lane arithmetic, so a body gives the
// same bits whichever path it took. Compiled for any x86-64, AVX2 and AVX-512, the widest the
// CPU has taken, all three alike to the last bit (no contraction of multiply and add).
#pragma once

#include "core/Types.hpp"

#include <cstddef>

namespace dem {

struct alignas(64) RotationLanes {
    static constexpr std::size_t kLanes = 16;
    double q[4][kLanes];      ///< orientation (w, x, y, z), body to world
    double omega[3][kLanes];  ///< world angular velocity
    double I[3][kLanes];      ///< principal moments
    double torque[3][kLanes]; ///< world torque
    /// after kickAndTurnLanes: lane k turned too fast for the lanes' series (a turn above 0.1
    /// rad); its results are not valid, and its body must take the scalar functions instead
    double fast[kLanes];

    /// Puts a body into lane k.
    void set(std::size_t k, const Quat& q, const Vec3& omega, const Vec3& I, const Vec3& torque);
    /// Lane k's orientation and angular velocity.
    Quat orientation(std::size_t k) const;
    Vec3 angularVelocity(std::size_t k) const;
};

/// For lanes [0, n): half a kick, omega += h J^-1 torque (J the world inertia tensor), then the
/// free rotation over dt (the first half of a velocity-Verlet step, Simulation::step).
void kickAndTurnLanes(RotationLanes& lanes, std::size_t n, double h, double dt);

/// For lanes [0, n): half a kick only (the closing half of the step).
void kickLanes(RotationLanes& lanes, std::size_t n, double h);

} // namespace dem
