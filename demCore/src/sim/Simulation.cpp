#include "sim/Simulation.hpp"

#include "walls/FlatTouchBatch.hpp"

#include "core/Error.hpp"
#include "core/Rotation.hpp"
#include "particles/RigidRotation.hpp"
#include "particles/RotationLanes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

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
    for (auto& tl : threadLocal_)
        tl.counter.records.clear();
}

void Simulation::chooseThreads() {
    // small systems run on fewer threads: a parallel region costs microseconds per step
    const std::size_t per = std::max<std::size_t>(1, minParticlesPerThread);
    const auto want = static_cast<int>(std::min<std::size_t>(particles.size() / per, 1 << 20));
    nThreads_ = std::clamp(want, 1, omp_get_max_threads());
}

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
        changed |= e->apply(*this);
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
    if (recordWallSamples) rateWallSamples();
}

void Simulation::rateWallSamples() {
    const ParticleStore& p = particles;
    for (WallSample& s : wallSamples_) {
        const Wall& wall = *walls[static_cast<std::size_t>(s.wall)];
        const Vec3 vRel = p.v[s.particle] + p.omega[s.particle].cross(s.arm) -
                          wall.surfaceVelocity(p.x[s.particle] + s.arm);
        s.impactPower = -s.normalDamping.dot(vRel);
        s.shearPower = -s.tangentialLoss.dot(vRel) + s.slipDissipation / dt;
    }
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

void Simulation::computeForces() {
    ParticleStore& p = particles;
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static) num_threads(nThreads_)
    for (std::size_t i = 0; i < n; ++i) {
        p.force[i] = p.mass[i] * gravity + p.fluidForce[i];
        p.torque[i] = p.fluidTorque[i];
    }
    // moving meshes: their candidates hold until the surface can have moved half a skin (the
    // particles have the other half)
    double wallSpeed = 0.0;
    for (const auto& w : walls)
        wallSpeed = std::max(wallSpeed, w->surfaceSpeedBound());
    wallTravel_ += dt * wallSpeed;
    if (wallTravel_ > 0.5 * skin) forceRebuild_ = true;
    if (forceRebuild_ || nlist_.needsRebuild(p, nThreads_)) {
        wallTravel_ = 0.0;
        const auto now = static_cast<std::int64_t>(step_);
        if (sortInterval > 0 && now - lastSortStep_ >= sortInterval) {
            sortByCell();
            lastSortStep_ = now;
        }
        nlist_.build(p, skin);
        wallList_.build(p, walls, skin);
        forceRebuild_ = false;
    } else {
        wallList_.refreshMoving(p, walls);
    }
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
    auto cells = [&](double c) {
        return (static_cast<double>(static_cast<long>(ext.x() / c) + 1) *
                (static_cast<long>(ext.y() / c) + 1) * (static_cast<long>(ext.z() / c) + 1));
    };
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

PairKernel Simulation::pairKernel() const {
    // The compiled loop of the particle pairs' law class, if every pair present uses the same
    // class (it casts each law to it); otherwise the generic loop.
    PairKernel k = nullptr;
    for (std::size_t a = 0; a < materials.size(); ++a)
        for (std::size_t b = a; b < materials.size(); ++b) {
            const ContactLaw* l = law(static_cast<int>(a), static_cast<int>(b));
            if (!l) continue;
            const PairKernel lk = l->pairKernel();
            if (!lk || (k && lk != k)) return &sweepPairs<ContactLaw>;
            k = lk;
        }
    return k ? k : &sweepPairs<ContactLaw>;
}

void Simulation::cachePairLaws() {
    const std::size_t nm = materials.size();
    lawOfTypes_.assign(nm * nm, nullptr);
    for (std::size_t k = 0; k < nm * nm; ++k)
        if (lawIndex.size() == lawOfTypes_.size() && lawIndex[k] >= 0)
            lawOfTypes_[k] = laws[static_cast<std::size_t>(lawIndex[k])].get();
    kernel_ = pairKernel();
}

void Simulation::pairContacts() {
    // The rows of the half list come in the list's fixed blocks. A pair's load goes to both
    // bodies: on the block's own rows straight into the particles, elsewhere into the block's
    // halo; the halos are then added into the particles in block order. So every sum has one
    // order, whatever thread ran a block and however many there are: the result is the same to
    // the last bit on any thread count.
    ParticleStore& p = particles;
    const std::size_t n = p.size();
    const int nThreads = nThreads_;
    threadLocal_.resize(static_cast<std::size_t>(nThreads));
    const int nm = static_cast<int>(materials.size());
    if (!kernel_ || lawOfTypes_.size() != static_cast<std::size_t>(nm * nm)) cachePairLaws();
    const auto& off = nlist_.offsets();
    const std::vector<RowBlock>& blocks = nlist_.rowBlocks();
    haloForce_.resize(nlist_.haloSize()); // each block empties its own halo
    haloTorque_.resize(nlist_.haloSize());
    if (blockClaims_.size() != blocks.size())
        blockClaims_ = std::vector<std::atomic<std::uint64_t>>(blocks.size());
    ++claimStamp_;
    constexpr std::size_t kSumChunk = 4096; // particles summed together
    const std::size_t nChunks = (n + kSumChunk - 1) / kSumChunk;

    const bool shapes = !nlist_.contactHints().empty();
    if (shapes) rotation_.resize(n);
#pragma omp parallel num_threads(nThreads)
    {
        ThreadLocal& tl = threadLocal_[omp_get_thread_num()];
        tl.counter.clear();
        if (shapes) {
            // once per particle, not once per pair (a body is in several); ends in a barrier
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i)
                if (!p.isSphere(i)) rotation_[i] = p.q[i].toRotationMatrix();
        }
        PairSweep sweep{p,
                        off.data(),
                        nlist_.neighbours().data(),
                        nlist_.history().data(),
                        lawOfTypes_.data(),
                        nm,
                        dt,
                        trackEnergy,
                        p.force.data(),
                        p.torque.data(),
                        tl.counter,
                        nlist_.contactHints().empty() ? nullptr : nlist_.contactHints().data(),
                        nlist_.hintTravel()};
        sweep.blocks = blocks.data();
        sweep.nBlocks = blocks.size();
        sweep.haloForce = haloForce_.data();
        sweep.haloTorque = haloTorque_.data();
        sweep.claims = blockClaims_.data();
        sweep.stamp = claimStamp_;
        if (shapes) sweep.rotation = rotation_.data();
        kernel_(sweep); // ends in its loop's barrier: every halo complete
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < nChunks; ++c) {
            const std::size_t a = c * kSumChunk, e = std::min(n, a + kSumChunk);
            for (const RowBlock& b : blocks) {
                // the halo's two parts: particles [lo, begin), then [end, hi)
                const Vec3* hf = haloForce_.data() + b.halo;
                const Vec3* ht = haloTorque_.data() + b.halo;
                const std::size_t parts[2][3] = {{b.lo, b.begin, 0},
                                                 {b.end, b.hi, std::size_t{b.begin} - b.lo}};
                for (const auto& part : parts) {
                    const std::size_t from = std::max(a, part[0]), to = std::min(e, part[1]);
                    if (from >= to) continue;
                    // as plain doubles, which vectorises
                    static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three doubles");
                    const std::size_t m = 3 * (to - from), h = part[2] + (from - part[0]);
                    double* f = p.force[from].data();
                    double* t = p.torque[from].data();
                    const double* fh = hf[h].data();
                    const double* th = ht[h].data();
                    for (std::size_t q = 0; q < m; ++q) {
                        f[q] += fh[q];
                        t[q] += th[q];
                    }
                }
            }
        }
    }
}

namespace {

/// Which touch of the last step each of this step's touches continues (-1: a new one): the same
/// element; on walls whose elements form one surface (meshes), else the unclaimed last touch whose
/// normal is nearest (within 25 degrees), so that a contact sliding onto the next triangle, or
/// over an edge, keeps its tangential spring.
std::array<int, Wall::kMaxTouches> matchTouches(const Wall& wall, const WallTouch* touch, int nt,
                                                const WallCandidate& wc) {
    std::array<int, Wall::kMaxTouches> from;
    from.fill(-1);
    bool claimed[Wall::kMaxTouches] = {};
    for (int k = 0; k < nt; ++k)
        for (int o = 0; o < Wall::kMaxTouches; ++o)
            if (!claimed[o] && wc.touch[o].element == touch[k].element) {
                from[k] = o, claimed[o] = true;
                break;
            }
    if (!wall.historyFollowsSurface()) return from;
    for (int k = 0; k < nt; ++k) {
        if (from[k] >= 0) continue;
        double best = 0.9; // cos 25 degrees
        for (int o = 0; o < Wall::kMaxTouches; ++o)
            if (!claimed[o] && wc.touch[o].element >= 0 &&
                wc.touch[o].normal.dot(touch[k].normal) > best)
                best = wc.touch[o].normal.dot(touch[k].normal), from[k] = o;
        if (from[k] >= 0) claimed[from[k]] = true;
    }
    return from;
}

} // namespace

void Simulation::wallContacts() {
    // Parallel over the particles that have wall candidates: a wall contact loads only its
    // particle (and the wall, summed per thread), and its history lives in the candidate.
    ParticleStore& p = particles;
    const int nm = static_cast<int>(materials.size());
    const std::size_t nw = walls.size();
    wallForce_.assign(nw, Vec3::Zero());
    wallTorque_.assign(nw, Vec3::Zero());
    if (nw == 0) return;
    const int nThreads = static_cast<int>(threadLocal_.size());
    const std::vector<std::uint32_t>& rows = wallList_.rows();
    std::vector<WallCandidate>& cand = wallList_.candidates();
    const std::size_t nRows = rows.empty() ? 0 : rows.size() - 1;
    // each wall's motion now, once for all its contacts
    wallMotion_.resize(nw);
    for (std::size_t w = 0; w < nw; ++w)
        wallMotion_[w] = walls[w]->surfaceMotion();

#pragma omp parallel num_threads(nThreads)
    {
        ThreadLocal& tl = threadLocal_[omp_get_thread_num()];
        tl.wallForce.assign(nw, Vec3::Zero());
        tl.wallTorque.assign(nw, Vec3::Zero());
        tl.wallSamples.clear();
        // the loads of candidate wc from its touches (in candidate order: the sums do not
        // depend on how the touches were found)
        auto settle = [&](WallCandidate & wc, const WallTouch* touch, int nt)
            __attribute__((always_inline)) {
            const std::size_t i = wc.particle;
            const auto w = static_cast<std::size_t>(wc.wall);
            const Wall& wall = *walls[w];
            const Motion::Field& motion = wallMotion_[w];
            if (nt == 0) {
                // most candidates touch nothing (they are within the skin): forget the
                // touches that ended, without building and copying a fresh set
                bool any = false;
                for (const WallTouchHistory& h : wc.touch)
                    any = any || h.element >= 0;
                if (any) wc.touch = {};
                return;
            }
            std::array<WallTouchHistory, Wall::kMaxTouches> next{};
            const std::array<int, Wall::kMaxTouches> from = matchTouches(wall, touch, nt, wc);
            for (int k = 0; k < nt; ++k) {
                const WallTouch& t = touch[k];
                ContactGeometry g;
                g.normal = t.normal;
                g.overlap = t.overlap;
                const Vec3& point = t.point;
                const Vec3 armI = point - p.x[i];
                g.vRel = p.v[i] + p.omega[i].cross(armI) - motion.velocityAt(point);
                g.omegaRel = p.omega[i] - motion.omega;
                g.effRadius = t.effRadius;
                g.effMass = p.mass[i];

                // the history of this touch from the last step, or a fresh one
                next[k].element = t.element;
                next[k].normal = t.normal;
                if (from[k] >= 0) next[k].history = wc.touch[from[k]].history;
                const ContactLaw* law = laws[lawIndex[p.type[i] * nm + wall.material()]].get();
                const ContactForce f = law->evaluate(g, next[k].history, dt);

                p.force[i] += f.force;
                p.torque[i] += armI.cross(f.force) + f.rollingTorque;
                tl.wallForce[w] -= f.force;
                tl.wallTorque[w] -= (point - motion.centre).cross(f.force) + f.rollingTorque;

                if (recordWallSamples)
                    tl.wallSamples.push_back(
                        {static_cast<std::int32_t>(w), t.facet >= 0 ? t.facet : t.element,
                         static_cast<std::uint32_t>(i), armI, t.normal, -f.force, 0.0, 0.0,
                         f.normalDamping, f.tangentialDamping + f.friction, f.slipDissipation});
                ++tl.counter.stats.wallContacts;
                tl.counter.count(t.overlap / (2.0 * p.equivalentRadius(i)), f);
                if (trackEnergy)
                    tl.counter.book(f, {static_cast<std::uint32_t>(i),
                                        -1 - static_cast<std::int32_t>(w), armI, Vec3::Zero(),
                                        f.force, f.normalDamping, f.tangentialDamping, f.friction,
                                        f.rollingTorque});
            }
            wc.touch = next; // touches that ended are forgotten
        };
        // Flat faces of one-exponent superquadrics are queued and their touches found a batch
        // at a time (the support points in vector lanes); such a particle's candidate of
        // another wall kind first empties the queue, so that the loads of each particle are
        // still added in candidate order.
        FlatTouchBatch batch;
        auto flush = [&] {
            if (batch.items() == 0) return;
            batch.evaluate(p);
            for (std::size_t q = 0; q < batch.items(); ++q)
                settle(cand[batch.tag(q)], batch.touches(q), batch.count(q));
            batch.clear();
        };
        WallTouch touch[Wall::kMaxTouches];
        FlatFace faces[Wall::kMaxTouches];
#pragma omp for schedule(static)
        for (std::size_t r = 0; r < nRows; ++r)
            for (std::uint32_t c = rows[r]; c < rows[r + 1]; ++c) {
                WallCandidate& wc = cand[c];
                const std::size_t i = wc.particle;
                const Wall& wall = *walls[static_cast<std::size_t>(wc.wall)];
                int nt = 0;
                if (!flatTouchesInLanes(p, i)) {
                    // spheres (the closed form) and two-exponent shapes gain nothing by a
                    // batch; none of their own loads is queued, so theirs keep their order
                    nt = wall.touchesOf(p, i, touch);
                } else {
                    const int nf = wall.flatFacesOf(p, i, faces);
                    if (nf > 0) {
                        if (!batch.fits(nf)) flush();
                        batch.add(p, i, faces, nf, c);
                        continue;
                    }
                    if (nf < 0) { // another wall kind: after the loads queued before it
                        flush();
                        nt = wall.touchesOf(p, i, touch);
                    } // nf = 0: loads nothing, needs no place in the order
                }
                settle(wc, touch, nt);
            }
        flush();
    }
    wallSamples_.clear();
    if (recordWallSamples)
        for (const ThreadLocal& tl : threadLocal_)
            wallSamples_.insert(wallSamples_.end(), tl.wallSamples.begin(), tl.wallSamples.end());
}

void Simulation::bookRecords(const std::vector<ContactRecord>& records, EnergyTally& t) const {
    const ParticleStore& p = particles;
    for (const ContactRecord& r : records) {
        Vec3 vRel = p.v[r.i] + p.omega[r.i].cross(r.armI);
        Vec3 wRel = p.omega[r.i];
        if (r.j >= 0) {
            vRel -= p.v[r.j] + p.omega[r.j].cross(r.armJ);
            wRel -= p.omega[r.j];
        } else {
            const Wall& wall = *walls[-1 - r.j];
            const Vec3 vw = wall.surfaceVelocity(p.x[r.i] + r.armI);
            const Vec3 ww = wall.angularVelocity();
            vRel -= vw;
            wRel -= ww;
            t.wallWork += dt * (r.force.dot(vw) + r.rollingTorque.dot(ww));
        }
        t.normalDamping -= dt * r.normalDamping.dot(vRel);
        t.tangentialDamping -= dt * r.tangentialDamping.dot(vRel);
        t.friction -= dt * r.friction.dot(vRel);
        t.rolling -= dt * r.rollingTorque.dot(wRel);
    }
}

void Simulation::bookEnergy() {
    // Work of each force part over the step, with the synchronised velocities v(n): with
    // velocity Verlet, sum_n dt F(n).v(n) equals the kinetic energy change exactly (up to
    // terms that vanish when no contact is active at the ends), so the budget closes.
    // Each thread books the pair contacts it evaluated; partial sums are added in thread order.
    const int nThreads = static_cast<int>(threadLocal_.size());
    std::vector<EnergyTally> partial(nThreads);
#pragma omp parallel for schedule(static, 1) num_threads(nThreads)
    for (int t = 0; t < nThreads; ++t)
        bookRecords(threadLocal_[t].counter.records, partial[t]);
    for (const EnergyTally& e : partial) {
        tally_.normalDamping += e.normalDamping;
        tally_.tangentialDamping += e.tangentialDamping;
        tally_.friction += e.friction;
        tally_.rolling += e.rolling;
        tally_.wallWork += e.wallWork;
    }
}

double Simulation::rotationalEnergy(std::size_t i) const {
    const ParticleStore& p = particles;
    if (p.isSphere(i)) return 0.5 / p.invInertia[i] * p.omega[i].squaredNorm();
    const Vec3 wb = p.q[i].conjugate() * p.omega[i];
    return 0.5 * wb.dot(p.principalInertia(i).cwiseProduct(wb));
}

double Simulation::mechanicalEnergy(std::size_t i) const {
    const ParticleStore& p = particles;
    return 0.5 * p.mass[i] * p.v[i].squaredNorm() + rotationalEnergy(i) -
           p.mass[i] * gravity.dot(p.x[i]);
}

EnergyBudget Simulation::energy() const {
    EnergyBudget b{0, 0, 0, stats_.elasticEnergy, tally_};
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.nOwned(); ++i) {
        b.translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        b.rotational += rotationalEnergy(i);
        b.potential -= p.mass[i] * gravity.dot(p.x[i]);
    }
    return b;
}

} // namespace dem
