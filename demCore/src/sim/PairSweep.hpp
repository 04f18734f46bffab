// The particle-pair force loop, written once and compiled for each contact law.
//
// A law's file instantiates sweepPairs<ItsLaw> (one line, see LinearSpringDashpot.cpp), so the
// compiler sees the law's evaluate() inside the loop: no virtual call per contact, and the energy
// parts of ContactForce vanish when no energy books are kept. sweepPairs<ContactLaw> is the
// generic loop used when the particle pairs of a case mix law classes.
//
// Called from inside an OpenMP parallel region by every thread. The rows of the half list come
// in fixed blocks (NeighbourList::rowBlocks). A block adds the loads of its own rows straight into
// the particles and those of other particles into a halo buffer of its own, which the caller adds
// into the particles in block order afterwards: no sum depends on which thread ran which block.
// This loop hands the blocks out statically (its energy records are then the same per thread every
// step); the batched loop hands them out as threads come free.
//
// Pairs with a non-spherical particle take the convex narrow phase (contact/ShapeContact.hpp)
// once their bounding spheres meet; that branch is compiled in only when the case has such
// particles, so sphere beds run the loop they always ran.
#pragma once

#include "contact/ContactBatch.hpp"
#include "contact/ContactLaw.hpp"
#include "contact/ShapeContact.hpp"
#include "core/BatchIsa.hpp"
#include "neighbour/NeighbourList.hpp"
#include "particles/ParticleStore.hpp"
#include "sim/ContactStats.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace dem {

/// Everything one thread's share of the pair loop reads and writes.
struct PairSweep {
    const ParticleStore& p;
    const std::uint32_t* offset; ///< CSR rows of the half neighbour list
    const std::uint32_t* neighbour;
    ContactHistory* history;             ///< beside each pair
    const ContactLaw* const* lawOfTypes; ///< [type_i * nTypes + type_j]
    int nTypes;
    double dt;
    bool energy; ///< keep a record of each contact (energy books, contact events)
    Vec3* force; ///< the particles' loads (a block adds its own rows' here, see BlockTarget)
    Vec3* torque;
    ContactCounter& counter;
    /// beside each pair, what the narrow phase keeps between steps
    /// (NeighbourList::contactHints); nullptr when every particle is a sphere
    NarrowPhaseHint* hint = nullptr;
    /// NeighbourList::hintTravel: a running bound on how far any two bodies can have closed on
    /// each other since the start. A pair found apart by a gap G at travel T stays apart while
    /// the travel is below T + G, and is not examined again until then.
    double travel = 0.0;
    ShapeContactSettings shapeSettings{};
    /// each non-spherical particle's rotation matrix (body to world) this step, computed once
    /// for all its pairs (nullptr: from the quaternions, pair by pair)
    const Mat3* rotation = nullptr;
    /// NeighbourList's near list (nearOffsets, nearSlots, nearNeighbours), drawn this step, for
    /// the batched sphere loop: the same touching pairs as the whole list, fewer to test.
    /// nullptr: the whole list.
    const std::uint32_t* nearOffset = nullptr;
    const std::uint32_t* nearSlot = nullptr;
    const std::uint32_t* nearNeighbour = nullptr;
    /// NeighbourList::rowBlocks, and the halo buffers (NeighbourList::haloSize loads each)
    const RowBlock* blocks = nullptr;
    std::size_t nBlocks = 0;
    Vec3* haloForce = nullptr;
    Vec3* haloTorque = nullptr;
    /// one per block: a block is this step's for the thread that swaps `stamp` into it first
    std::atomic<std::uint64_t>* claims = nullptr;
    std::uint64_t stamp = 0; ///< this step's, different from every earlier step's
    /// where the open block's loads go (openBlock)
    struct BlockTarget {
        Vec3 *force, *torque;         ///< the particles'
        Vec3 *haloForce, *haloTorque; ///< the block's halo
        std::size_t begin, end, lo;   ///< the block's rows, and the first particle it loads

        /// Adds a load of particle j: straight to the particle when it is a row of this block
        /// (no other block writes there), else to the block's halo, added afterwards.
        DEM_ALWAYS_INLINE void add(std::size_t j, const Vec3& f, const Vec3& t) {
            if (j - begin < end - begin) {
                force[j] += f;
                torque[j] += t;
            } else {
                const std::size_t h = j < begin ? j - lo : begin - lo + (j - end);
                haloForce[h] += f;
                haloTorque[h] += t;
            }
        }
    } target{};
};

/// Makes block b the target of the sweep's loads and empties its halo.
inline void openBlock(PairSweep& s, const RowBlock& b) {
    const std::size_t n = (b.begin - b.lo) + (b.hi - b.end);
    s.target = {s.force, s.torque, s.haloForce + b.halo, s.haloTorque + b.halo, b.begin,
                b.end,   b.lo};
    std::fill(s.target.haloForce, s.target.haloForce + n, Vec3::Zero());
    std::fill(s.target.haloTorque, s.target.haloTorque + n, Vec3::Zero());
}

namespace detail {

/// The law's non-virtual compute() where the class has one, else the virtual evaluate().
template <class Law>
DEM_ALWAYS_INLINE ContactForce evaluateLaw(const Law& law, const ContactGeometry& g,
                                           ContactHistory& h, double dt) {
    if constexpr (std::is_same_v<Law, ContactLaw>)
        return law.evaluate(g, h, dt);
    else
        return law.compute(g, h, dt);
}

/// pairs of a row examined together (rows of large particles among small ones are long)
constexpr std::uint32_t kChunk = 64;

/// Particle i of the store as the narrow phase sees it, written into b in place; rotation: the
/// particles' rotation matrices, or nullptr to make i's from its quaternion. A sphere's rotation
/// is left as it was (the narrow phase does not read it).
inline void setContactBody(ContactBody& b, const ParticleStore& p, std::size_t i,
                           const Mat3* rotation) {
    const std::int32_t k = p.shape[i];
    b.x = p.x[i];
    b.radius = p.radius[i];
    if (k < 0) {
        b.shape = nullptr;
        return;
    }
    b.shape = &p.shapes[static_cast<std::size_t>(k)].geometry;
    b.rotation = rotation ? rotation[i] : Mat3(p.q[i].toRotationMatrix());
}

/// The same as a fresh value (a sphere's rotation the identity).
inline ContactBody contactBody(const ParticleStore& p, std::size_t i,
                               const Mat3* rotation = nullptr) {
    ContactBody b;
    setContactBody(b, p, i, rotation);
    return b;
}

/// Whether Law evaluates batches of sphere contacts (has computeBatch, see LinearSpringDashpot).
template <class Law, class = void> struct HasBatch : std::false_type {};
template <class Law>
struct HasBatch<Law, std::void_t<decltype(std::declval<const Law&>().computeBatch(
                         std::declval<SphereContactBatch&>(), 0.0))>> : std::true_type {};

/// Law::computeBatch compiled for each instruction set, the widest the CPU has taken (the same
/// bits in all: core/BatchIsa.hpp).
template <class Law> void lawBatchGeneric(const Law& law, SphereContactBatch& b, double dt) {
    law.computeBatch(b, dt);
}
#if defined(__x86_64__) && defined(__GNUC__)
template <class Law>
__attribute__((target("avx2"))) void lawBatchAvx2(const Law& law, SphereContactBatch& b,
                                                  double dt) {
    law.computeBatch(b, dt);
}
template <class Law>
__attribute__((target("avx512f,avx512vl,avx512dq"))) void
lawBatchAvx512(const Law& law, SphereContactBatch& b, double dt) {
    law.computeBatch(b, dt);
}
#endif
template <class Law> void lawBatch(const Law& law, SphereContactBatch& b, double dt) {
    switch (batchIsa()) {
#if defined(__x86_64__) && defined(__GNUC__)
    case BatchIsa::avx512:
        lawBatchAvx512(law, b, dt);
        return;
    case BatchIsa::avx2:
        lawBatchAvx2(law, b, dt);
        return;
#endif
    default:
        lawBatchGeneric(law, b, dt);
    }
}

/// The touching pairs of one flush of the narrow phase, for a law that takes batches: its
/// evaluation of one contact is a chain of square roots and divisions, so the contacts of a
/// flush run side by side in vector lanes (as sphere contacts do, BatchedSphereSweep.hpp).
template <class Law> struct ShapeLawLanes {
    SphereContactBatch b; ///< (lanes [0, b.n) written before use: no initialisation)
    const Law* law = nullptr;
    std::uint32_t i[kShapeBatch], j[kShapeBatch], k[kShapeBatch];
    Vec3 ai[kShapeBatch], aj[kShapeBatch]; ///< arms from each centre to the contact point
    double frac[kShapeBatch];              ///< overlap / smaller diameter
};

/// Evaluates the lanes' law and adds the loads, springs and counts back, in lane order (which is
/// the pairs' order: the sums are those of one contact after the other).
template <class Law> void runShapeLaw(PairSweep& s, ShapeLawLanes<Law>& L) {
    SphereContactBatch& b = L.b;
    if (b.n == 0) return;
    lawBatch(*L.law, b, s.dt);
    for (unsigned c = 0; c < b.n; ++c) {
        const Vec3 f(b.fx[c], b.fy[c], b.fz[c]);
        const Vec3 roll = b.rolling ? Vec3(b.tx[c], b.ty[c], b.tz[c]) : Vec3::Zero();
        s.target.add(L.i[c], f, L.ai[c].cross(f) + roll);
        s.target.add(L.j[c], -f, -(L.aj[c].cross(f) + roll));
        s.history[L.k[c]].tangentialSpring = Vec3(b.sx[c], b.sy[c], b.sz[c]);
        s.counter.count(L.frac[c], b.elastic[c]);
    }
    b.n = 0;
}

/// Pairs with a non-spherical particle waiting for the narrow phase, which takes them a batch at a
/// time (shapeContacts: their first evaluations run together in vector lanes).
template <class Law> struct PendingShapes {
    ContactBody bi[kShapeBatch], bj[kShapeBatch];
    Vec3 guess[kShapeBatch];
    std::uint32_t i[kShapeBatch], j[kShapeBatch], k[kShapeBatch];
    const Law* law[kShapeBatch];
    std::size_t n = 0;
};

/// The narrow phase of the pending pairs, then the law with arms from the centres to each
/// contact point. The loads go through the block's target (i is a row of the block, so its own
/// go straight to the particle).
template <class Law, bool Energy> void flushShapes(PairSweep& s, PendingShapes<Law>& pend) {
    if (pend.n == 0) return;
    ShapeContact cs[kShapeBatch];
    shapeContacts(pend.bi, pend.bj, pend.guess, pend.n, cs, s.shapeSettings);
    const ParticleStore& p = s.p;
    // without energy books a law with computeBatch takes the touching pairs in lanes
    constexpr bool kLanes = !Energy && HasBatch<Law>::value;
    std::conditional_t<kLanes, ShapeLawLanes<Law>, char> lanes; // (empty: b.n starts at 0)
    for (std::size_t b = 0; b < pend.n; ++b) {
        const ShapeContact& c = cs[b];
        const std::uint32_t i = pend.i[b], j = pend.j[b], k = pend.k[b];
        NarrowPhaseHint& hint = s.hint[k];
        s.counter.countShape(c);
        hint.direction = -c.normal; // the optimum, or the separating direction: next step's start
        hint.clearUntil = c.touching ? 0.0 : s.travel - c.overlap; // apart: overlap is minus a gap
        if (!c.touching) {
            s.history[k].reset();
            continue;
        }
        const Vec3 ai = c.point - p.x[i], aj = c.point - p.x[j];
        ContactGeometry g;
        g.normal = c.normal;
        g.overlap = c.overlap;
        g.vRel = p.v[i] + p.omega[i].cross(ai) - p.v[j] - p.omega[j].cross(aj);
        g.omegaRel = p.omega[i] - p.omega[j];
        const double rei = p.equivalentRadius(i), rej = p.equivalentRadius(j);
        g.effRadius = rei * rej / (rei + rej);
        g.effMass = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
        g.viscosity = std::min(p.liquidViscosity[i], p.liquidViscosity[j]);
        if constexpr (kLanes) {
            if (pend.law[b] != lanes.law) { // one law per batch (one material: never taken)
                runShapeLaw(s, lanes);
                lanes.law = pend.law[b];
            }
            SphereContactBatch& L = lanes.b;
            const unsigned c = L.n++;
            L.nx[c] = g.normal.x(), L.ny[c] = g.normal.y(), L.nz[c] = g.normal.z();
            L.overlap[c] = g.overlap;
            L.vx[c] = g.vRel.x(), L.vy[c] = g.vRel.y(), L.vz[c] = g.vRel.z();
            L.wx[c] = g.omegaRel.x(), L.wy[c] = g.omegaRel.y(), L.wz[c] = g.omegaRel.z();
            L.effRadius[c] = g.effRadius;
            L.effMass[c] = g.effMass;
            const Vec3& spring = s.history[k].tangentialSpring;
            L.sx[c] = spring.x(), L.sy[c] = spring.y(), L.sz[c] = spring.z();
            lanes.i[c] = i, lanes.j[c] = j, lanes.k[c] = k;
            lanes.ai[c] = ai, lanes.aj[c] = aj;
            lanes.frac[c] = g.overlap / (2.0 * std::min(rei, rej));
            continue;
        }
        const ContactForce f = evaluateLaw(*pend.law[b], g, s.history[k], s.dt);
        s.target.add(i, f.force, ai.cross(f.force) + f.rollingTorque);
        s.target.add(j, -f.force, -(aj.cross(f.force) + f.rollingTorque));
        s.counter.count(g.overlap / (2.0 * std::min(rei, rej)), f);
        if constexpr (Energy)
            s.counter.book(f,
                           {i, static_cast<std::int32_t>(j), ai, aj, f.force, f.normalDamping,
                            f.tangentialDamping, f.friction, f.rollingTorque},
                           c.normal, c.overlap, -1);
    }
    if constexpr (kLanes) runShapeLaw(s, lanes);
    pend.n = 0;
}

/// One pair (i, j) with a non-spherical particle whose bounding spheres overlap (list slot k):
/// skipped while it is certainly apart, else queued for the narrow phase.
template <class Law, bool Energy>
void shapedPair(PairSweep& s, std::uint32_t i, std::uint32_t j, std::uint32_t k, const Law& law,
                PendingShapes<Law>& pend) {
    const NarrowPhaseHint& hint = s.hint[k];
    if (hint.clearUntil > s.travel) { // still certainly apart
        ++s.counter.stats.shapeSkipped;
        return;
    }
    const std::size_t b = pend.n++;
    setContactBody(pend.bi[b], s.p, i, s.rotation);
    setContactBody(pend.bj[b], s.p, j, s.rotation);
    pend.guess[b] = hint.direction;
    pend.i[b] = i, pend.j[b] = j, pend.k[b] = k;
    pend.law[b] = &law;
    if (pend.n == kShapeBatch) flushShapes<Law, Energy>(s, pend);
}

/// Rows [begin, end) of the open block (openBlock).
template <class Law, bool Energy, bool Shapes>
void sweepRows(PairSweep& s, std::size_t begin, std::size_t end) {
    const ParticleStore& p = s.p;
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.omega.data();
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    const int* type = p.type.data();
    const std::int32_t* shape = p.shape.data();
    const double* liquid = p.liquidViscosity.data();
    Vec3* F = s.force;
    Vec3* T = s.torque;
    std::conditional_t<Shapes, PendingShapes<Law>, char> pending{}; // (none in sphere runs)
    for (std::size_t i = begin; i < end; ++i) {
        const Vec3 xi = x[i], vi = v[i], wi = w[i];
        const double ri = rad[i], mi = mass[i];
        const ContactLaw* const* lawRow = s.lawOfTypes + type[i] * s.nTypes;
        Vec3 Fi = Vec3::Zero(), Ti = Vec3::Zero(); // i's loads, added once after its row
        // Two passes over the row, a chunk at a time: first pick the pairs that touch (without
        // a branch: about half the pairs of a dense bed touch, so the branch would mispredict
        // often), then evaluate those.
        for (std::uint32_t k0 = s.offset[i]; k0 < s.offset[i + 1]; k0 += kChunk) {
            const std::uint32_t k1 = std::min<std::uint32_t>(s.offset[i + 1], k0 + kChunk);
            std::uint32_t touching[kChunk];
            unsigned m = 0;
            for (std::uint32_t k = k0; k < k1; ++k) {
                const double rs = ri + rad[s.neighbour[k]];
                const bool t = (xi - x[s.neighbour[k]]).squaredNorm() < rs * rs;
                touching[m] = k;
                m += t;
                // apart: the next touch starts fresh (a multiply, not a branch)
                s.history[k].tangentialSpring *= static_cast<double>(t);
                s.history[k].damping *= static_cast<double>(t);
                if constexpr (Shapes) {
                    s.hint[k].direction *= static_cast<double>(t);
                    s.hint[k].clearUntil *= static_cast<double>(t);
                }
            }
            for (unsigned c = 0; c < m; ++c) {
                const std::uint32_t k = touching[c];
                const std::uint32_t j = s.neighbour[k];
                if constexpr (Shapes) {
                    if (shape[i] >= 0 || shape[j] >= 0) {
                        shapedPair<Law, Energy>(s, static_cast<std::uint32_t>(i), j, k,
                                                static_cast<const Law&>(*lawRow[type[j]]), pending);
                        continue;
                    }
                }
                const Vec3 d = xi - x[j];
                const double rj = rad[j];
                const double rs = ri + rj;
                const double dist = std::sqrt(d.squaredNorm());
                ContactGeometry g;
                g.normal = dist > 0.0 ? Vec3(d * (1.0 / dist)) : Vec3::UnitZ();
                g.overlap = rs - dist;
                // Contact point in the middle of the overlap: arms -ai n from i, +aj n from j.
                // Then vRel = vi + wi x (-ai n) - vj - wj x (aj n) = vi - vj - (ai wi + aj wj)
                // x n.
                const double ai = ri - 0.5 * g.overlap, aj = rj - 0.5 * g.overlap;
                g.vRel = vi - v[j] - (ai * wi + aj * w[j]).cross(g.normal);
                g.omegaRel = wi - w[j];
                g.effRadius = ri * rj / rs;
                g.effMass = mi * mass[j] / (mi + mass[j]);
                g.viscosity = std::min(liquid[i], liquid[j]); // wet only if both are

                const Law& law = static_cast<const Law&>(*lawRow[type[j]]);
                const ContactForce f = evaluateLaw(law, g, s.history[k], s.dt);

                // torques: arm x F with both arms along n, so one cross product serves both
                const Vec3 nxf = g.normal.cross(f.force);
                Fi += f.force;
                s.target.add(j, -f.force, -(aj * nxf + f.rollingTorque));
                Ti += -ai * nxf + f.rollingTorque;

                s.counter.count(g.overlap / (2.0 * std::min(ri, rj)), f);
                if constexpr (Energy)
                    s.counter.book(f,
                                   {static_cast<std::uint32_t>(i), static_cast<std::int32_t>(j),
                                    Vec3(-ai * g.normal), Vec3(aj * g.normal), f.force,
                                    f.normalDamping, f.tangentialDamping, f.friction,
                                    f.rollingTorque},
                                   g.normal, g.overlap, -1);
            }
        }
        F[i] += Fi; // a row of this block: no other block writes there
        T[i] += Ti;
    }
    if constexpr (Shapes) flushShapes<Law, Energy>(s, pending);
}

template <class Law, bool Energy, bool Shapes> void sweepPairsImpl(PairSweep& s) {
#pragma omp for schedule(static)
    for (std::size_t blk = 0; blk < s.nBlocks; ++blk) {
        openBlock(s, s.blocks[blk]);
        sweepRows<Law, Energy, Shapes>(s, s.blocks[blk].begin, s.blocks[blk].end);
    }
}

/// The batched pair loop of sphere runs without energy books (sim/BatchedSphereSweep.hpp; the
/// law's file includes it).
template <class Law> void sweepSpheresBatched(PairSweep& s);

} // namespace detail

/// The pair loop for law class Law: every law of the sweep must be a Law (or derived from it).
template <class Law> void sweepPairs(PairSweep& s) {
    if (s.hint) {
        if (s.energy)
            detail::sweepPairsImpl<Law, true, true>(s);
        else
            detail::sweepPairsImpl<Law, false, true>(s);
    } else {
        if (s.energy)
            detail::sweepPairsImpl<Law, true, false>(s);
        else if constexpr (detail::HasBatch<Law>::value)
            detail::sweepSpheresBatched<Law>(s);
        else
            detail::sweepPairsImpl<Law, false, false>(s);
    }
}

} // namespace dem
