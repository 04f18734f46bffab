// The pair loop of sphere runs without energy books, a batch of touching pairs at a time.
//
// The scalar loop (sweepPairsImpl) finishes one contact before it starts the next, so it waits
// on the latency of each contact's chain of square roots and divisions. Here the touching pairs
// of the list are first collected, across row ends, into a SphereContactBatch; the geometry and
// the law (its computeBatch) then run lane by lane in loops the compiler vectorises, and the
// loads are scattered back in list order. Each row's own loads are still summed over the row and
// added once, as in the scalar loop.
//
// The rows come in the neighbour list's fixed blocks (PairSweep.hpp), which go to threads as
// they come free.
//
// The loop is compiled three times: for any x86-64 (SSE2), for AVX2 and for AVX-512, and the
// widest the CPU has is picked once at run time. None contracts a multiply and an add into one
// rounding (the build has -ffp-contract=off), and IEEE rounds every other operation alike in any
// vector width, so the three give the same numbers to the last bit: a run does not depend on
// the machine it ran on.
//
// Included by the file of each law that has computeBatch (LinearSpringDashpot.cpp,
// HertzMindlin.cpp).
#pragma once

#include "core/BatchIsa.hpp"
#include "sim/PairSweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>

namespace dem {

namespace detail {

/// Where the picking stopped: the next list slot (or near-list entry) to look at, in row i.
struct BatchCursor {
    std::size_t i;
    std::uint32_t k;
};

/// The lanes' pairs: row particle, other particle and list slot.
struct BatchLanes {
    std::uint32_t i[SphereContactBatch::kLanes];
    std::uint32_t j[SphereContactBatch::kLanes];
    std::uint32_t k[SphereContactBatch::kLanes];
};

/// Collects touching pairs of rows [cur.i, end) from entry cur.k on into the lanes, until the
/// batch is full, the rows end, or a pair needs another law than the batch's (then `law` is
/// left for the next batch to take up). Pairs found apart get a fresh spring. Near: the rows
/// of the near list (PairSweep::nearOffset), else of the whole list.
template <class Law, bool Near>
DEM_ALWAYS_INLINE void pickTouching(const PairSweep& s, BatchCursor& cur, std::size_t end,
                                    const Law*& law, SphereContactBatch& b, BatchLanes& lanes) {
    constexpr unsigned L = SphereContactBatch::kLanes;
    const Vec3* x = s.p.x.data();
    const double* rad = s.p.radius.data();
    const int* type = s.p.type.data();
    const std::uint32_t* rows = Near ? s.nearOffset : s.offset;
    const std::uint32_t* other = Near ? s.nearNeighbour : s.neighbour;
    b.n = 0;
    for (; cur.i < end; cur.k = rows[++cur.i]) {
        const std::size_t i = cur.i;
        const Vec3 xi = x[i];
        const double ri = rad[i];
        const ContactLaw* const* lawRow = s.lawOfTypes + type[i] * s.nTypes;
        const std::uint32_t qEnd = rows[i + 1];
        for (std::uint32_t q = cur.k; q < qEnd; ++q) {
            const std::uint32_t j = other[q];
            const std::uint32_t k = Near ? s.nearSlot[q] : q;
            const double rs = ri + rad[j];
            const bool t = (xi - x[j]).squaredNorm() < rs * rs;
            // apart: the next touch starts fresh (a multiply, not a branch)
            s.history[k].tangentialSpring *= static_cast<double>(t);
            const Law* l = static_cast<const Law*>(lawRow[type[j]]);
            if ((l != law) & t) { // one law per batch (one material: never taken)
                if (b.n > 0) {
                    cur.k = q; // this pair starts the next batch
                    return;
                }
                law = l;
            }
            // The pair goes into the next lane, kept only if it touches: no branch (about
            // half the listed pairs of a dense bed touch, so a branch would mispredict often).
            lanes.i[b.n] = static_cast<std::uint32_t>(i);
            lanes.j[b.n] = j;
            lanes.k[b.n] = k;
            b.n += t;
            if (b.n == L) {
                cur.k = q + 1;
                return;
            }
        }
    }
}

/// Rows [begin, end) of the half list (of its near list: Near): this thread's share.
template <class Law, bool Near>
DEM_ALWAYS_INLINE void sweepSphereRowsBody(PairSweep& s, std::size_t begin, std::size_t end) {
    constexpr unsigned L = SphereContactBatch::kLanes;
    const ParticleStore& p = s.p;
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.omega.data();
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    ContactHistory* hist = s.history;
    Vec3* F = s.force; // the particles': the rows are this block's
    Vec3* T = s.torque;
    PairSweep::BlockTarget& target = s.target;
    ContactStats& stats = s.counter.stats;

    SphereContactBatch b;
    BatchLanes lanes;
    BatchCursor cur{begin, begin < end ? (Near ? s.nearOffset : s.offset)[begin] : 0};
    const Law* law = nullptr;
    constexpr std::size_t kNoRow = ~std::size_t{0};
    std::size_t row = kNoRow; // the row whose own loads Fi, Ti are being summed
    Vec3 Fi = Vec3::Zero(), Ti = Vec3::Zero();

    for (;;) {
        pickTouching<Law, Near>(s, cur, end, law, b, lanes);
        const unsigned n = b.n;
        if (n == 0) break;

        alignas(64) double dx[L], dy[L], dz[L], ri[L], rj[L], mi[L], mj[L];
        alignas(64) double vx[L], vy[L], vz[L], wix[L], wiy[L], wiz[L], wjx[L], wjy[L], wjz[L];
        alignas(64) double armI[L], armJ[L], frac[L];
        for (unsigned c = 0; c < n; ++c) { // gather (scalar: the lanes are scattered in memory)
            const std::uint32_t i = lanes.i[c], j = lanes.j[c];
            dx[c] = x[i].x() - x[j].x();
            dy[c] = x[i].y() - x[j].y();
            dz[c] = x[i].z() - x[j].z();
            vx[c] = v[i].x() - v[j].x();
            vy[c] = v[i].y() - v[j].y();
            vz[c] = v[i].z() - v[j].z();
            wix[c] = w[i].x();
            wiy[c] = w[i].y();
            wiz[c] = w[i].z();
            wjx[c] = w[j].x();
            wjy[c] = w[j].y();
            wjz[c] = w[j].z();
            ri[c] = rad[i];
            rj[c] = rad[j];
            mi[c] = mass[i];
            mj[c] = mass[j];
            const Vec3& spring = hist[lanes.k[c]].tangentialSpring;
            b.sx[c] = spring.x();
            b.sy[c] = spring.y();
            b.sz[c] = spring.z();
        }
#pragma omp simd
        for (unsigned c = 0; c < n; ++c) { // geometry, as in sweepPairsImpl
            const double dist = std::sqrt(dx[c] * dx[c] + dy[c] * dy[c] + dz[c] * dz[c]);
            const double rs = ri[c] + rj[c];
            const bool apart = quietGreater(dist, 0.0);     // else coincident centres: normal +z
            const double inv0 = 1.0 / (apart ? dist : 1.0); // (unconditional: see ContactBatch)
            const double inv = apart ? inv0 : 0.0;
            const double nx = dx[c] * inv, ny = dy[c] * inv, nz = apart ? dz[c] * inv : 1.0;
            const double ov = rs - dist;
            const double ai = ri[c] - 0.5 * ov, aj = rj[c] - 0.5 * ov;
            // vRel = vi - vj - (ai wi + aj wj) x n (arms along -n from i and +n from j)
            const double Wx = ai * wix[c] + aj * wjx[c], Wy = ai * wiy[c] + aj * wjy[c],
                         Wz = ai * wiz[c] + aj * wjz[c];
            b.nx[c] = nx;
            b.ny[c] = ny;
            b.nz[c] = nz;
            b.overlap[c] = ov;
            b.vx[c] = vx[c] - (Wy * nz - Wz * ny);
            b.vy[c] = vy[c] - (Wz * nx - Wx * nz);
            b.vz[c] = vz[c] - (Wx * ny - Wy * nx);
            b.wx[c] = wix[c] - wjx[c];
            b.wy[c] = wiy[c] - wjy[c];
            b.wz[c] = wiz[c] - wjz[c];
            b.effRadius[c] = ri[c] * rj[c] / rs;
            b.effMass[c] = mi[c] * mj[c] / (mi[c] + mj[c]);
            armI[c] = ai;
            armJ[c] = aj;
            frac[c] = ov / (2.0 * (__builtin_isless(ri[c], rj[c]) ? ri[c] : rj[c]));
        }
        law->computeBatch(b, s.dt);
        for (unsigned c = 0; c < n; ++c) { // scatter, in list order
            const std::uint32_t i = lanes.i[c], j = lanes.j[c];
            if (i != row) {
                if (row != kNoRow) {
                    F[row] += Fi;
                    T[row] += Ti;
                }
                row = i;
                Fi.setZero();
                Ti.setZero();
            }
            const Vec3 f(b.fx[c], b.fy[c], b.fz[c]);
            const Vec3 roll = b.rolling ? Vec3(b.tx[c], b.ty[c], b.tz[c]) : Vec3::Zero();
            // torques: arm x F with both arms along n, so one cross product serves both
            const Vec3 nxf = Vec3(b.nx[c], b.ny[c], b.nz[c]).cross(f);
            Fi += f;
            target.add(j, -f, -(armJ[c] * nxf + roll));
            Ti += -armI[c] * nxf + roll;
            hist[lanes.k[c]].tangentialSpring = Vec3(b.sx[c], b.sy[c], b.sz[c]);
        }
        double sumFrac = 0.0, maxFrac = stats.maxOverlap, energy = 0.0;
        for (unsigned c = 0; c < n; ++c) {
            sumFrac += frac[c];
            maxFrac = std::max(maxFrac, frac[c]);
            energy += b.elastic[c];
        }
        stats.contacts += n;
        stats.meanOverlap += sumFrac;
        stats.maxOverlap = maxFrac;
        stats.elasticEnergy += energy;
    }
    if (row != kNoRow) {
        F[row] += Fi;
        T[row] += Ti;
    }
}

template <class Law, bool Near>
void sweepSphereRowsGeneric(PairSweep& s, std::size_t begin, std::size_t end) {
    sweepSphereRowsBody<Law, Near>(s, begin, end);
}

#if defined(__x86_64__) && defined(__GNUC__)
template <class Law, bool Near>
__attribute__((target("avx2"))) void sweepSphereRowsAvx2(PairSweep& s, std::size_t begin,
                                                         std::size_t end) {
    sweepSphereRowsBody<Law, Near>(s, begin, end);
}

template <class Law, bool Near>
__attribute__((target("avx512f,avx512vl,avx512dq"))) void
sweepSphereRowsAvx512(PairSweep& s, std::size_t begin, std::size_t end) {
    sweepSphereRowsBody<Law, Near>(s, begin, end);
}
#endif

template <class Law> void sweepSpheresBatched(PairSweep& s) {
    // Each thread first takes its own share of the blocks, in order (a contiguous stretch of
    // particles, as the other loops of the step split them, so their data is still in its
    // cache), then helps with the others' from their far ends. A block is run by whoever
    // claims it first; the blocks' sums do not depend on who that was (PairSweep.hpp), so this
    // costs no determinism, and a thread on a slower or busier core simply runs fewer blocks.
    const BatchIsa isa = batchIsa();
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    auto share = [&](std::size_t u) { return s.nBlocks * u / nt; }; // first block of thread u
    auto run = [&](std::size_t blk) {
        if (s.claims[blk].exchange(s.stamp, std::memory_order_relaxed) == s.stamp) return;
        const RowBlock& b = s.blocks[blk];
        openBlock(s, b);
        const bool near = s.nearOffset != nullptr;
        switch (isa) {
#if defined(__x86_64__) && defined(__GNUC__)
        case BatchIsa::avx512:
            (near ? sweepSphereRowsAvx512<Law, true>
                  : sweepSphereRowsAvx512<Law, false>)(s, b.begin, b.end);
            break;
        case BatchIsa::avx2:
            (near ? sweepSphereRowsAvx2<Law, true> : sweepSphereRowsAvx2<Law, false>)(s, b.begin,
                                                                                      b.end);
            break;
#endif
        default:
            (near ? sweepSphereRowsGeneric<Law, true>
                  : sweepSphereRowsGeneric<Law, false>)(s, b.begin, b.end);
        }
    };
    for (std::size_t blk = share(t); blk < share(t + 1); ++blk)
        run(blk);
    for (std::size_t u = 1; u < nt; ++u) {
        const std::size_t other = (t + u) % nt;
        for (std::size_t blk = share(other + 1); blk-- > share(other);)
            run(blk);
    }
#pragma omp barrier // every halo complete before they are summed
}

} // namespace detail
} // namespace dem
