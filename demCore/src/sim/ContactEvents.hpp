// Contact events: how analyses watch every contact of a run without an edit in the engine.
//
// An observer (a function object: collision spectra, force distributions, wear, wall stresses)
// registers with Simulation::addObserver. After each step, once the velocities are synchronised
// (the closing half kick), the engine hands every observer
//   - contacts(): each particle-particle and particle-wall contact of the step (ContactEvent), in
//     a fixed order for a given thread count;
//   - collisionsEnded(): each collision whose last step was the one before (Collision: its start,
//     end, peak normal force, impulse and the energy each dissipative part took over it), for
//     observers that ask (wantsCollisions).
// The engine keeps the per-contact records these come from only while an observer or the
// energy books want them: with no observer a step does nothing more than before.
//
// Energies are those the energy books take (Simulation::bookEnergy): the work of each force
// part over the step with the step's end velocities, so summed over all events they equal the
// increments of the energy function's columns.
#pragma once

#include "core/Types.hpp"

#include <cstdint>
#include <vector>

namespace dem {

class Simulation;

/// One contact of one step. i is the particle the force is reported on; j the other particle,
/// or a wall (wall >= 0, j = -1).
struct ContactEvent {
    std::uint32_t i = 0;              ///< particle index in the store (this step's order)
    std::int32_t j = -1;              ///< the other particle's index, or -1 for a wall
    std::int32_t wall = -1;           ///< the wall's index (Simulation::walls), or -1 for a pair
    std::int32_t facet = -1;          ///< a wall's element or triangle the contact is booked on
    ParticleId idI = 0;               ///< stable ids
    ParticleId idJ = -1;              ///< -1 for a wall
    int materialI = 0, materialJ = 0; ///< materialJ: the wall's for a wall
    Vec3 point;                       ///< contact point (world), m
    Vec3 normal;                      ///< unit, from j (or the wall) into i
    double overlap = 0.0;             ///< m
    Vec3 force;                       ///< total contact force on i, N (j or the wall: minus it)
    Vec3 rollingTorque;               ///< rolling-resistance couple on i, N m
    Vec3 velocity;        ///< i's surface velocity minus j's (or the wall's) at the point, m/s
    Vec3 angularVelocity; ///< omega_i - omega_j (or the wall's), rad/s
    // the dissipative parts of the force (ContactForce), N
    Vec3 normalDamping, tangentialDamping, friction;
    double slip = 0.0; ///< spring energy released by sliding in the step, J
    /// m_i m_j / (m_i + m_j), or m_i with a wall (kg): the mass of the relative motion
    double effectiveMass = 0.0;

    /// Normal force, N (positive pushes i away from j).
    double normalForce() const { return force.dot(normal); }
    Vec3 tangentialForce() const { return force - normalForce() * normal; }
    /// Relative normal speed, m/s: negative while approaching.
    double normalSpeed() const { return velocity.dot(normal); }
    Vec3 tangentialVelocity() const { return velocity - normalSpeed() * normal; }
    // Energy each dissipative part took in the step of length dt, J (>= 0 up to round-off).
    double normalDampingEnergy(double dt) const { return -dt * normalDamping.dot(velocity); }
    double tangentialDampingEnergy(double dt) const {
        return -dt * tangentialDamping.dot(velocity);
    }
    /// sliding: the friction force's work and the spring energy the slip released
    double frictionEnergy(double dt) const { return -dt * friction.dot(velocity) + slip; }
    double rollingEnergy(double dt) const { return -dt * rollingTorque.dot(angularVelocity); }
    double dissipated(double dt) const {
        return normalDampingEnergy(dt) + tangentialDampingEnergy(dt) + frictionEnergy(dt) +
               rollingEnergy(dt);
    }
};

/// One collision: the steps a pair (or a particle and a wall) stayed in contact without a break.
/// A particle touching a wall at several elements at once is one collision with that wall.
struct Collision {
    ParticleId idI = 0, idJ = -1; ///< idJ = -1 for a wall
    std::int32_t wall = -1;
    std::int32_t facet = -1; ///< with a wall: the element or triangle of its first step
    int materialI = 0, materialJ = 0;
    double start = 0.0, end = 0.0; ///< times of its first and last step, s
    std::uint64_t steps = 0;
    /// normal approach speed at first touch, m/s (>= 0 closing): at the end of its first step,
    /// with the half of that step's normal impulse that had acted taken back
    double impactSpeed = 0.0;
    double effectiveMass = 0.0; ///< of the relative motion (ContactEvent::effectiveMass), kg
    /// the two particles' masses (kg) and volume-equivalent diameters (m); 0 for a wall's j
    double massI = 0.0, massJ = 0.0, diameterI = 0.0, diameterJ = 0.0;
    double tangentialSpeed = 0.0; ///< |tangential relative velocity| at its first step, m/s
    double peakNormalForce = 0.0; ///< largest normal force of one step, N
    double normalImpulse = 0.0;   ///< sum over its steps of dt * normal force, N s
    // energy taken over the whole collision, J
    double normalDamping = 0.0, tangentialDamping = 0.0, friction = 0.0, rolling = 0.0;
    Vec3 firstPoint; ///< where it started
    double dissipated() const { return normalDamping + tangentialDamping + friction + rolling; }
    /// The kinetic energy of the normal approach at first touch, 1/2 m* v_n^2 (J): what the
    /// normal spring and dashpot take up by the deepest point of a collision.
    double impactEnergy() const { return 0.5 * effectiveMass * impactSpeed * impactSpeed; }
};

/// What an analysis implements to watch the contacts. Every hook is optional.
class ContactObserver {
  public:
    virtual ~ContactObserver() = default;
    /// Which contacts to record (the engine keeps records of these only). An observer may still
    /// see the others, when another observer asked for them.
    virtual bool wantsPairContacts() const { return true; }
    virtual bool wantsWallContacts() const { return true; }
    /// Whether the engine should follow collisions from start to end for it.
    virtual bool wantsCollisions() const { return false; }
    /// Every recorded contact of the step just done (sim.time() is its end).
    virtual void contacts(const Simulation& /*sim*/, const std::vector<ContactEvent>& /*events*/) {}
    /// Every collision that ended with the step before this one, in order of (idI, idJ, wall).
    virtual void collisionsEnded(const Simulation& /*sim*/,
                                 const std::vector<Collision>& /*ended*/) {}
};

} // namespace dem
