// The DEM driver: owns the state and advances it one step at a time.
//
//   kick-drift (v += dt/2 F/m, x += dt v) -> walls to t+dt -> inlets, outlets -> body forces
//   -> neighbour list -> particle and wall contacts -> kick (v += dt/2 F/m) -> energy books
//   -> contact events to the observers
//
// The engine knows no case file and no analysis: the case layer (case/) builds it, analyses
// watch it through ContactObserver (sim/ContactEvents.hpp). Its parts, one file each:
// Simulation.cpp (set-up, the force evaluation), Integrator.cpp (the step), PairContacts.cpp,
// WallContacts.cpp, EnergyBooks.cpp, ContactEvents.cpp.
//
// Velocity Verlet is second order and time-reversible; damping forces see the half-step
// velocity. The dissipated work of every dashpot and friction force is booked with the
// synchronised velocities of the step, which makes the energy budget close (see docs/models).
#pragma once

#include "contact/ContactLaw.hpp"
#include "neighbour/NeighbourList.hpp"
#include "particles/ParticleStore.hpp"
#include "sim/CollisionTracker.hpp"
#include "sim/ContactEvents.hpp"
#include "sim/ContactStats.hpp"
#include "sim/LiquidPool.hpp"
#include "sim/PairSweep.hpp"
#include "sim/ParticleExchange.hpp"
#include "walls/Wall.hpp"
#include "walls/WallContactList.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace dem {

/// Cumulative work and dissipation, J.
struct EnergyTally {
    double normalDamping = 0.0;
    double tangentialDamping = 0.0;
    double friction = 0.0;
    double rolling = 0.0;
    double wallWork = 0.0; ///< work done on the particles by moving walls
    double removed = 0.0;  ///< mechanical energy carried out by removed particles (outlets)
    double inserted = 0.0; ///< mechanical energy brought in by created particles (inlets)
    double dissipated() const { return normalDamping + tangentialDamping + friction + rolling; }
};

/// Snapshot of the energy budget at the current step.
struct EnergyBudget {
    double translational, rotational, potential, elastic;
    EnergyTally tally;
    double total() const { return translational + rotational + potential + elastic; }
};

/// The smallest effective mass particle i can present in a collision: its mass for a sphere;
/// for other shapes the least inertia a blow off the centre line meets (the time step uses it).
double collisionMass(const ParticleStore& p, std::size_t i);

class Simulation {
  public:
    // ---- set-up -------------------------------------------------------------------------
    std::vector<Material> materials;
    /// law for each material pair, lawIndex[a * nMaterials + b]; set them with setLaw (the pair
    /// loop keeps a table of them that setLaw renews)
    std::vector<std::unique_ptr<ContactLaw>> laws;
    std::vector<int> lawIndex;
    std::vector<std::unique_ptr<Wall>> walls;
    /// inlets and outlets, applied in this order every step after the drift
    std::vector<std::unique_ptr<ParticleExchange>> exchanges;
    ParticleStore particles;

    Vec3 gravity = Vec3(0, 0, -9.81);
    /// the liquid of wet contacts in a dry run (off: a coupled fluid sets the particles'
    /// liquidViscosity, or the contacts are dry)
    LiquidPool liquid;
    double dt = 0.0;
    double skin = 0.0; ///< absolute neighbour skin, m
    /// the near list's skin as a fraction of `skin` (NeighbourList::refreshNear), for the
    /// batched pair loop of spheres: a smaller one tests fewer pairs and redraws more often;
    /// the results do not depend on it. 0 (the default): the whole list. On the drum benchmark
    /// it did not pay: 93.0 s at 0.25 against 91.5 s off (docs/PERFORMANCE.md)
    double nearSkinFraction = 0.0;
    bool trackEnergy = true; ///< book dissipation every step (a second pass over contacts)
    /// turn the spheres' orientations with their spin (it does not enter a sphere's dynamics:
    /// output only); off, spheres keep the orientation they started with
    bool sphereOrientation = true;
    /// re-order particles along the cell grid at the first neighbour rebuild this many steps
    /// after the last re-order (memory locality); 0 disables
    std::int64_t sortInterval = 1000;
    /// OpenMP threads used: at most one per this many particles (and at most the OpenMP
    /// maximum), so that small systems are not slowed down by parallel start-up and barriers
    std::size_t minParticlesPerThread = 500;

    /// Sets the law for a material pair (both orders).
    void setLaw(int a, int b, std::unique_ptr<ContactLaw> law);
    const ContactLaw* law(int a, int b) const;
    /// The pairs that can meet without a law: among these particle materials, and each of them
    /// with every wall's material ("glass-steel, ..."; empty when every pair has one).
    std::string missingLaws(const std::set<int>& particleMaterials) const;
    int materialIndex(const std::string& name) const; ///< -1 if unknown

    /// Smallest binary collision time over all pairs present (particle-particle, particle-wall),
    /// at the reference impact speed.
    double minCollisionTime(double impactSpeed) const;

    // ---- running ------------------------------------------------------------------------
    /// Computes the forces of the initial state (call once before the first step of a fresh run).
    void initialise();
    void step();

    double time() const { return time_; }
    std::uint64_t stepCount() const { return step_; }
    void setClock(double t, std::uint64_t step) { time_ = t, step_ = step; }

    const EnergyTally& tally() const { return tally_; }
    EnergyTally& tally() { return tally_; }
    const ContactStats& contactStats() const { return stats_; }
    /// kinetic (both kinds) plus potential energy of particle i, J
    double mechanicalEnergy(std::size_t i) const;
    double rotationalEnergy(std::size_t i) const;
    /// A particle that will appear later (an inlet's lightest): the time step allows for it.
    struct ExpectedParticle {
        int type;
        double mass, radius;
    };
    void expectParticle(int type, double mass, double radius) {
        expected_.push_back({type, mass, radius});
    }
    const std::vector<ExpectedParticle>& expectedParticles() const { return expected_; }
    EnergyBudget energy() const;

    NeighbourList& neighbourList() { return nlist_; }
    const NeighbourList& neighbourList() const { return nlist_; }

    /// particle-wall candidates and their contact history
    WallContactList& wallContactList() { return wallList_; }
    const WallContactList& wallContactList() const { return wallList_; }

    /// Per-wall force and torque (about the wall's motion origin) of the last step, on the wall.
    const std::vector<Vec3>& wallForces() const { return wallForce_; }
    const std::vector<Vec3>& wallTorques() const { return wallTorque_; }

    /// Registers an analysis that watches every contact of each step (ContactEvents.hpp); the
    /// caller keeps it alive while it is registered. The engine keeps the records it needs
    /// only while some observer (or the energy books) reads them.
    void addObserver(ContactObserver* o);
    void removeObserver(ContactObserver* o);
    /// Ends the collisions still open (the end of a run) and hands them to the observers that
    /// follow collisions.
    void closeCollisions();
    /// the collisions being followed (restart state)
    const CollisionTracker& collisionTracker() const { return collisions_; }
    CollisionTracker& collisionTracker() { return collisions_; }
    /// the contacts of the last step, as the observers got them (empty without observers)
    const std::vector<ContactEvent>& contactEvents() const { return events_; }

    std::mt19937_64& rng() { return rng_; }
    const std::mt19937_64& rng() const { return rng_; }

    /// Rebuild the neighbour list on the next step regardless of displacement (after particles
    /// were added, removed or re-ordered).
    void invalidateNeighbours() { forceRebuild_ = true; }

    /// step of the last spatial re-order (restart state)
    std::int64_t lastSortStep() const { return lastSortStep_; }
    void setLastSortStep(std::int64_t s) { lastSortStep_ = s; }
    /// how far moving meshes can have moved since the last rebuild (restarts keep it)
    double wallTravel() const { return wallTravel_; }
    void setWallTravel(double d) { wallTravel_ = d; }

    /// Restart support: puts back what the last force evaluation left behind.
    void restoreStepState(const ContactStats& s, std::vector<Vec3> wallForce,
                          std::vector<Vec3> wallTorque) {
        stats_ = s;
        wallForce_ = std::move(wallForce);
        wallTorque_ = std::move(wallTorque);
        forceRebuild_ = false;
    }

  private:
    void computeForces();
    /// A position is not finite: stops the run at this step with a RunError naming the
    /// particles (up to five) and the likely cause (the last step's deepest overlap, the time
    /// step against the binary collision time).
    [[noreturn]] void throwBlowUp() const;
    void sortByCell();
    /// Advances the neighbour list's hint clock by this step's motion bound (non-spheres only).
    void advanceHintTravel();
    void pairContacts();
    void wallContacts();
    void bookEnergy();
    /// The step's contact events to the observers, once the velocities are synchronised.
    void publishContacts();
    void bookRecords(const std::vector<ContactRecord>& records, EnergyTally& t) const;
    /// The relative motion at a recorded contact with the particles' velocities now: i's
    /// surface velocity and spin less j's, or less the wall's (given too); shared by the
    /// energy books and the contact events, which must take the same numbers.
    struct RelativeMotion {
        Vec3 velocity, spin;
        Vec3 wallVelocity = Vec3::Zero(), wallSpin = Vec3::Zero();
    };
    DEM_ALWAYS_INLINE RelativeMotion relativeMotion(const ContactRecord& r) const {
        const ParticleStore& p = particles;
        RelativeMotion m{p.v[r.i] + p.omega[r.i].cross(r.armI), p.omega[r.i]};
        if (r.j >= 0) {
            m.velocity -= p.v[r.j] + p.omega[r.j].cross(r.armJ);
            m.spin -= p.omega[r.j];
        } else {
            const Wall& wall = *walls[static_cast<std::size_t>(-1 - r.j)];
            m.wallVelocity = wall.surfaceVelocity(p.x[r.i] + r.armI);
            m.wallSpin = wall.angularVelocity();
            m.velocity -= m.wallVelocity;
            m.spin -= m.wallSpin;
        }
        return m;
    }
    PairKernel pairKernel() const;
    /// the laws by type pair as plain pointers, and the pair loop for them: set up on the first
    /// step after the laws change, so the step itself allocates nothing
    void cachePairLaws();
    std::vector<const ContactLaw*> lawOfTypes_;
    PairKernel kernel_ = nullptr;
    void chooseThreads();
    int nThreads_ = 1;

    /// per-thread scratch of the contact loops
    struct ThreadLocal {
        std::vector<Vec3> wallForce, wallTorque;
        ContactCounter counter;
    };
    std::vector<ThreadLocal> threadLocal_;
    /// the pair loop's loads beyond each block's rows (NeighbourList::rowBlocks)
    std::vector<Vec3> haloForce_, haloTorque_;
    /// the non-spherical particles' rotation matrices of this step (PairSweep::rotation)
    std::vector<Mat3> rotation_;
    std::vector<Motion::Field> wallMotion_; ///< each wall's, this step (wallContacts)
    /// who runs each block this step (PairSweep::claims); the stamp counts the pair loops run
    std::vector<std::atomic<std::uint64_t>> blockClaims_;
    std::uint64_t claimStamp_ = 0;

    NeighbourList nlist_;
    WallContactList wallList_;
    std::vector<Vec3> wallForce_, wallTorque_;
    /// whether this step's contact loops keep records (computeForces decides)
    bool pairRecords_ = false, wallRecords_ = false;
    std::vector<ContactObserver*> observers_;
    std::vector<ContactEvent> events_;
    CollisionTracker collisions_;
    std::vector<Collision> ended_;
    EnergyTally tally_;
    ContactStats stats_;
    double time_ = 0.0;
    std::uint64_t step_ = 0;
    bool forceRebuild_ = true;
    bool nearThisStep_ = false; ///< the pair loop reads the near list this step
    std::vector<ExpectedParticle> expected_;
    double wallTravel_ = 0.0; ///< how far moving meshes can have moved since the last build
    std::int64_t lastSortStep_ = std::numeric_limits<std::int64_t>::min() / 2;
    std::mt19937_64 rng_{12345};
};

} // namespace dem
