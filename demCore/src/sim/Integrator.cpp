// One time step (Simulation::step): velocity Verlet with the rotation of non-spherical bodies
// a lane batch at a time, the walls moved, inlets and outlets, the forces, the closing kick, then
// the energy books and the contact events of the step.
#include "sim/Simulation.hpp"

#include "core/Rotation.hpp"
#include "particles/RigidRotation.hpp"
#include "particles/RotationLanes.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace dem {

void Simulation::step() {
    ParticleStore& p = particles;
    const std::size_t n = p.nOwned();
    const double h = 0.5 * dt;
    const bool turnSpheres = sphereOrientation;
    chooseThreads();

#pragma omp parallel num_threads(nThreads_)
    {
        // asymmetric bodies: omega changes between kicks too (Euler's equations); they are
        // turned a lane batch at a time (particles/RotationLanes.hpp)
        RotationLanes lanes;
        std::size_t body[RotationLanes::kLanes];
        std::size_t m = 0;
        auto turnBodies = [&] {
            kickAndTurnLanes(lanes, m, h, dt);
            for (std::size_t k = 0; k < m; ++k) {
                const std::size_t i = body[k];
                if (lanes.fast[k] != 0.0) { // too fast a turn for the lanes' series
                    const Vec3 I = p.principalInertia(i);
                    kickAngularMomentum(p.q[i], p.omega[i], I, p.torque[i], h);
                    freeRotationOmega(p.q[i], p.omega[i], I, dt);
                } else {
                    p.q[i] = lanes.orientation(k);
                    p.omega[i] = lanes.angularVelocity(k);
                }
            }
            m = 0;
        };
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < n; ++i) {
            p.v[i] += h * p.invMass[i] * p.force[i];
            p.x[i] += dt * p.v[i];
            if (p.isSphere(i)) {
                p.omega[i] += h * p.invInertia[i] * p.torque[i];
                if (turnSpheres) p.q[i] = rotatedBy(p.q[i], p.omega[i], dt);
            } else {
                lanes.set(m, p.q[i], p.omega[i], p.principalInertia(i), p.torque[i]);
                body[m++] = i;
                if (m == RotationLanes::kLanes) turnBodies();
            }
        }
        if (m > 0) turnBodies();
    }

    if (!nlist_.contactHints().empty()) advanceHintTravel();
    time_ += dt;
    ++step_;
    for (auto& w : walls)
        w->setTime(time_);
    // inlets and outlets act on the drifted state, before its forces
    const ParticleId firstNew = p.nextId();
    bool changed = false;
    for (auto& e : exchanges)
        changed |= e->exchange(*this);
    if (changed) forceRebuild_ = true;

    computeForces();

    // the closing half kick; a particle created in this step starts at t(n+1) with its own
    // velocity, so it has no half step to close
    const std::size_t nNow = p.nOwned();
#pragma omp parallel num_threads(nThreads_)
    {
        RotationLanes lanes;
        std::size_t body[RotationLanes::kLanes];
        std::size_t m = 0;
        auto kickBodies = [&] {
            kickLanes(lanes, m, h);
            for (std::size_t k = 0; k < m; ++k)
                p.omega[body[k]] = lanes.angularVelocity(k);
            m = 0;
        };
#pragma omp for schedule(static) nowait
        for (std::size_t i = 0; i < nNow; ++i) {
            if (changed && p.id[i] >= firstNew) continue;
            p.v[i] += h * p.invMass[i] * p.force[i];
            if (p.isSphere(i)) {
                p.omega[i] += h * p.invInertia[i] * p.torque[i];
            } else {
                lanes.set(m, p.q[i], p.omega[i], p.principalInertia(i), p.torque[i]);
                body[m++] = i;
                if (m == RotationLanes::kLanes) kickBodies();
            }
        }
        if (m > 0) kickBodies();
    }

    if (trackEnergy) bookEnergy();
    if (!observers_.empty()) publishContacts();
}

void Simulation::advanceHintTravel() {
    // How far two bodies can have closed on each other in the drift just done: each moved by
    // |v| dt and turned by |w| dt, which shifts its support function by at most R_b |w| dt
    // (R_b its bounding radius). The fastest body bounds every pair; the factor 2 covers the
    // difference between these velocities and the ones the drift used.
    const ParticleStore& p = particles;
    const std::size_t n = p.nOwned();
    double v2 = 0.0, w2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(nThreads_) reduction(max : v2, w2)
    for (std::size_t i = 0; i < n; ++i) {
        v2 = std::max(v2, p.v[i].squaredNorm());
        if (!p.isSphere(i)) // a sphere's support does not change as it turns
            w2 = std::max(w2, p.radius[i] * p.radius[i] * p.omega[i].squaredNorm());
    }
    nlist_.hintTravel() += 2.0 * 2.0 * dt * (std::sqrt(v2) + std::sqrt(w2));
}

} // namespace dem
