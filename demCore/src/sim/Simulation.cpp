// The DEM driver's set-up and the force evaluation of a step (Simulation.hpp). The step itself is
// in Integrator.cpp, the particle-pair and wall contact loops in PairContacts.cpp and
// WallContacts.cpp, the energy books in EnergyBooks.cpp, the contact events in ContactEvents.cpp.
#include "sim/Simulation.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>
#include <sstream>

namespace dem {

void Simulation::setLaw(int a, int b, std::unique_ptr<ContactLaw> law) {
    const int n = static_cast<int>(materials.size());
    if (lawIndex.size() != static_cast<std::size_t>(n * n)) lawIndex.assign(n * n, -1);
    laws.push_back(std::move(law));
    kernel_ = nullptr; // the pair loop's law table is set up again
    const int k = static_cast<int>(laws.size()) - 1;
    lawIndex[a * n + b] = k;
    lawIndex[b * n + a] = k;
}

const ContactLaw* Simulation::law(int a, int b) const {
    const int n = static_cast<int>(materials.size());
    const int k = lawIndex.empty() ? -1 : lawIndex[a * n + b];
    return k < 0 ? nullptr : laws[k].get();
}

std::string Simulation::missingLaws(const std::set<int>& particleMaterials) const {
    std::set<int> wallMats;
    for (const auto& w : walls)
        wallMats.insert(w->material());
    std::string missing;
    auto need = [&](int a, int b) {
        if (law(a, b)) return;
        const std::string pair = materials[a].name + "-" + materials[b].name;
        if (missing.find(pair) == std::string::npos)
            missing += (missing.empty() ? "" : ", ") + pair;
    };
    for (int a : particleMaterials) {
        for (int b : particleMaterials)
            need(std::min(a, b), std::max(a, b));
        for (int w : wallMats)
            need(a, w);
    }
    return missing;
}

int Simulation::materialIndex(const std::string& name) const {
    for (std::size_t k = 0; k < materials.size(); ++k)
        if (materials[k].name == name) return static_cast<int>(k);
    return -1;
}

double collisionMass(const ParticleStore& p, std::size_t i) {
    // A blow at surface point x (from the centre) along the normal n there meets the inertia
    // 1 / (1/m + (x cross n) . I^-1 (x cross n)): m for a sphere, less for a body hit off its
    // centre line. The shape's largest such compliance is searched once per shape.
    if (p.isSphere(i)) return p.mass[i];
    const ShapeProperties& sp = p.shapes[static_cast<std::size_t>(p.shape[i])].properties;
    return p.mass[i] / (1.0 + sp.volume * sp.turningCompliance);
}

double Simulation::minCollisionTime(double impactSpeed) const {
    // For each material present among the particles, the lightest and smallest member sets the
    // shortest collision: pair it with every other type's lightest, and with every wall.
    const std::size_t nm = materials.size();
    std::vector<double> minMass(nm, std::numeric_limits<double>::infinity());
    std::vector<double> minRadius(nm, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int t = particles.type[i];
        minMass[t] = std::min(minMass[t], collisionMass(particles, i));
        minRadius[t] = std::min(minRadius[t], particles.radius[i]);
    }
    for (const ExpectedParticle& e : expected_) {
        minMass[e.type] = std::min(minMass[e.type], e.mass);
        minRadius[e.type] = std::min(minRadius[e.type], e.radius);
    }
    double tc = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < nm; ++a) {
        if (!std::isfinite(minMass[a])) continue;
        for (std::size_t b = a; b < nm; ++b) {
            if (!std::isfinite(minMass[b])) continue;
            const ContactLaw* l = law(static_cast<int>(a), static_cast<int>(b));
            if (!l) continue;
            const double m = minMass[a] * minMass[b] / (minMass[a] + minMass[b]);
            const double r = minRadius[a] * minRadius[b] / (minRadius[a] + minRadius[b]);
            tc = std::min(tc, l->collisionTime(m, r, impactSpeed));
        }
        for (const auto& w : walls) {
            const ContactLaw* l = law(static_cast<int>(a), w->material());
            if (l) tc = std::min(tc, l->collisionTime(minMass[a], minRadius[a], impactSpeed));
        }
    }
    return tc;
}

void Simulation::initialise() {
    chooseThreads();
    for (auto& w : walls)
        w->setTime(time_);
    forceRebuild_ = true;
    computeForces();
    // the initial state has no step to book
    for (auto& tl : threadLocal_) {
        tl.counter.records.clear();
        tl.counter.geometry.clear();
    }
}

void Simulation::chooseThreads() {
    // small systems run on fewer threads: a parallel region costs microseconds per step
    const std::size_t per = std::max<std::size_t>(1, minParticlesPerThread);
    const auto want = static_cast<int>(std::min<std::size_t>(particles.size() / per, 1 << 20));
    nThreads_ = std::clamp(want, 1, omp_get_max_threads());
}

void Simulation::throwBlowUp() const {
    const ParticleStore& p = particles;
    std::ostringstream msg;
    msg.precision(4);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.x[i].allFinite() && p.v[i].allFinite()) continue;
        if (++bad > 5) continue;
        msg << (bad == 1 ? "" : "; ") << "particle " << p.id[i] << " (radius " << p.radius[i]
            << " m) at (" << p.x[i].transpose() << ") m, velocity (" << p.v[i].transpose()
            << ") m/s";
    }
    std::ostringstream head;
    head.precision(6);
    head << "the run blew up at step " << step_ << " (time " << time_ << " s): " << bad
         << " particle" << (bad == 1 ? "" : "s") << " no longer finite: ";
    std::ostringstream cause;
    cause.precision(3);
    const double tc = minCollisionTime(1.0);
    cause << ". The last step's deepest overlap was " << 100 * stats_.maxOverlap
          << " % of a radius";
    if (stats_.maxOverlap > 0.1)
        cause << ": contacts that deep are too soft for the impacts or the time step too long "
                 "for their stiffness (lower time.timeStep or raise time.stepsPerCollision, or "
                 "stiffen the contacts)";
    else
        cause << ": the kick came from outside the grain contacts (a fluid's force, a wall's "
                 "motion, a body turning too fast for the step)";
    if (std::isfinite(tc) && tc > 0)
        cause << "; the time step is 1/" << tc / dt << " of the shortest binary collision time ("
              << tc << " s at 1 m/s)";
    throw RunError(head.str() + msg.str() + cause.str());
}

void Simulation::computeForces() {
    // the records of this step's contacts are kept for whoever reads them: the energy books, and
    // the observers that asked for pair or wall contacts (ContactEvents.hpp)
    pairRecords_ = wallRecords_ = trackEnergy;
    for (const ContactObserver* o : observers_) {
        pairRecords_ = pairRecords_ || o->wantsPairContacts();
        wallRecords_ = wallRecords_ || o->wantsWallContacts();
    }
    ParticleStore& p = particles;
    const std::size_t n = p.size();
    const bool pool = liquid.on; // else a coupled fluid sets the liquid, or there is none
#pragma omp parallel for schedule(static) num_threads(nThreads_)
    for (std::size_t i = 0; i < n; ++i) {
        p.force[i] = p.mass[i] * gravity + p.fluidForce[i];
        p.torque[i] = p.fluidTorque[i];
        if (pool) p.liquidViscosity[i] = liquidViscosityAt(liquid, p.x[i]);
    }
    // moving meshes: their candidates hold until the surface can have moved half a skin (the
    // particles have the other half)
    double wallSpeed = 0.0;
    for (const auto& w : walls)
        wallSpeed = std::max(wallSpeed, w->surfaceSpeedBound());
    wallTravel_ += dt * wallSpeed;
    if (wallTravel_ > 0.5 * skin) forceRebuild_ = true;
    bool blewUp = false;
    const bool moved = nlist_.needsRebuild(p, nThreads_, &blewUp);
    if (blewUp) throwBlowUp();
    if (forceRebuild_ || moved) {
        wallTravel_ = 0.0;
        const auto now = static_cast<std::int64_t>(step_);
        if (sortInterval > 0 && now - lastSortStep_ >= sortInterval) {
            sortByCell();
            lastSortStep_ = now;
        }
        nlist_.build(p, skin, nThreads_);
        wallList_.build(p, walls, skin, nThreads_);
        forceRebuild_ = false;
    } else {
        wallList_.refreshMoving(p, walls);
    }
    // spheres without contact records take the batched loop, which reads the near list
    nearThisStep_ = nearSkinFraction > 0 && p.shapes.empty() && !pairRecords_;
    if (nearThisStep_) nlist_.refreshNear(p, nearSkinFraction * skin, nThreads_);
    stats_ = ContactStats{};
    pairContacts();
    wallContacts();
    // gather what the threads counted, in thread order (deterministic for a thread count)
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (const ThreadLocal& tl : threadLocal_) {
            wallForce_[w] += tl.wallForce[w];
            wallTorque_[w] += tl.wallTorque[w];
        }
    for (const ThreadLocal& tl : threadLocal_) {
        stats_.add(tl.counter.stats);
        if (trackEnergy) tally_.friction += tl.counter.slip;
    }
    if (stats_.contacts > 0) stats_.meanOverlap /= static_cast<double>(stats_.contacts);
}

void Simulation::sortByCell() {
    // Counting sort along a grid of cells the size of the largest contact reach: particles that
    // meet are then close in memory. Everything that outlives the order is keyed by id.
    ParticleStore& p = particles;
    const std::size_t n = p.size();
    if (n < 2) return;
    Vec3 lo = p.x[0], hi = p.x[0];
    double rMax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = lo.cwiseMin(p.x[i]);
        hi = hi.cwiseMax(p.x[i]);
        rMax = std::max(rMax, p.radius[i]);
    }
    double h = 2.0 * rMax + skin;
    const Vec3 ext = hi - lo;
    // counted in doubles: a particle flung far makes the extent too large for integers
    auto cells = [&](double c) {
        return (std::floor(ext.x() / c) + 1) * (std::floor(ext.y() / c) + 1) *
               (std::floor(ext.z() / c) + 1);
    };
    if (!ext.allFinite() || !(h > 0)) return; // the step's blow-up check names the particles
    while (cells(h) > 2.0 * static_cast<double>(n))
        h *= 2.0;
    const long nx = static_cast<long>(ext.x() / h) + 1, ny = static_cast<long>(ext.y() / h) + 1;
    const long nz = static_cast<long>(ext.z() / h) + 1;
    std::vector<std::size_t> key(n), count(static_cast<std::size_t>(nx * ny * nz) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const long cx = std::min(nx - 1, static_cast<long>((p.x[i].x() - lo.x()) / h));
        const long cy = std::min(ny - 1, static_cast<long>((p.x[i].y() - lo.y()) / h));
        const long cz = std::min(nz - 1, static_cast<long>((p.x[i].z() - lo.z()) / h));
        key[i] = static_cast<std::size_t>((cz * ny + cy) * nx + cx);
        ++count[key[i] + 1];
    }
    for (std::size_t c = 1; c < count.size(); ++c)
        count[c] += count[c - 1];
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[count[key[i]]++] = i;
    p.reorder(order); // the wall list follows by id at the rebuild that comes next
}

} // namespace dem
