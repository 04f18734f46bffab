// The particle-pair contacts of a step: the compiled pair loop of the laws present
// (sim/PairSweep.hpp), run over the neighbour list's fixed blocks, and the halos added back in
// block order, so that the loads do not depend on the thread count.
#include "sim/Simulation.hpp"

#include <algorithm>
#include <omp.h>

namespace dem {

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
        tl.counter.keepGeometry = !observers_.empty();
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
                        pairRecords_,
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
        if (nearThisStep_) {
            sweep.nearOffset = nlist_.nearOffsets().data();
            sweep.nearSlot = nlist_.nearSlots().data();
            sweep.nearNeighbour = nlist_.nearNeighbours().data();
        }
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

} // namespace dem
