// Verlet neighbour list with skin, built from a hierarchy of cell grids.
//
// Each particle is binned in the grid level whose cells just fit its diameter plus the skin
// (cell sizes double from level to level). A particle searches its own level and every coarser
// one, so the work per particle stays bounded for wide size distributions (10:1 and beyond)
// where a single grid sized for the largest particle would put ~1000 small ones in a cell.
//
// The list is "half": each pair appears once, stored under one of its two particles (CSR).
// Contact history lives in a slot beside each pair, so the force loop touches contiguous memory;
// it is carried across rebuilds by particle id (without a hash table: each old pair is looked up
// in the two short rows it can be in), so re-ordering never loses it.
#pragma once

#include "contact/ContactGeometry.hpp"
#include "particles/ParticleStore.hpp"

#include <cstdint>
#include <vector>

namespace dem {

struct SavedContact {
    ParticleId a, b; ///< a < b; the history is a's relative to b
    ContactHistory history;
};

/// A block of consecutive rows of the half list, and the span of particles its pairs load.
/// The pair loop adds a block's loads on its own rows straight into those particles, and the
/// rest (its halo: particles [lo, begin) and [end, hi)) into a buffer of the block's own; the
/// halos are then added into the particles in block order (Simulation::pairContacts). Which
/// thread ran a block then changes no sum, so a run gives the same numbers, to the last bit, on
/// any number of threads.
struct RowBlock {
    std::uint32_t begin = 0, end = 0; ///< rows [begin, end)
    std::uint32_t lo = 0, hi = 0;     ///< every pair of these rows loads particles in [lo, hi)
    std::size_t halo = 0;             ///< where its halo starts in the halo buffers
};

class NeighbourList {
  public:
    /// Builds pairs closer than ri + rj + skin from the current positions; history of pairs that
    /// carried state (a non-zero spring) is kept. The search and the carrying of history run on
    /// `threads` threads, each over a contiguous range of rows: the list is the same for any
    /// number of them.
    void build(const ParticleStore& p, double skin, int threads = 1);

    /// Builds from given reference positions (restart: reproduces the list a run had).
    void buildFrom(const ParticleStore& p, const std::vector<Vec3>& refPositions, double skin,
                   int threads = 1);

    /// True when some particle moved more than half the skin since the last build. Checked on
    /// `threads` OpenMP threads: it reads every position each step, and a serial pass there
    /// would cap the threaded speed-up. With `nonFinite`, also says whether some position is
    /// not finite (a run that blew up: the same pass, so the check costs nothing).
    bool needsRebuild(const ParticleStore& p, int threads = 1, bool* nonFinite = nullptr) const;

    /// The near list: the listed pairs closer than ri + rj + nearSkin when it was drawn, in the
    /// list's order, as slots into it (nearSlots: the slot, nearNeighbours: j, per row between
    /// nearOffsets). It is drawn again after every build and whenever a particle has moved half
    /// of nearSkin since; the pairs it leaves out are apart until then, and their springs are
    /// zeroed as the pair loop zeroes those of pairs found apart. So a loop over the near list
    /// meets the same touching pairs in the same order as one over the whole list (the same
    /// numbers, to the last bit) and tests fewer that are apart: the skin must cover the
    /// travel between rebuilds (~200 steps), the near skin only that between redraws.
    void refreshNear(const ParticleStore& p, double nearSkin, int threads = 1);
    const std::vector<std::uint32_t>& nearOffsets() const { return nearOffset_; }
    const std::vector<std::uint32_t>& nearSlots() const { return nearSlot_; }
    const std::vector<std::uint32_t>& nearNeighbours() const { return nearNeighbour_; }
    std::size_t nearDraws() const { return nearDraws_; }

    std::size_t nPairs() const { return neighbour_.size(); }
    std::size_t builds() const { return builds_; }

    // CSR access for the force loop
    const std::vector<std::uint32_t>& offsets() const { return offset_; }
    const std::vector<std::uint32_t>& neighbours() const { return neighbour_; }
    /// Expected pair-loop work of rows [0, i), for cutting the rows into blocks: listed pairs
    /// plus kTouchWork more per pair that touched when the list was built
    /// (docs/models/neighbourSearch.md). A function of the list's reference positions, so a
    /// restarted run cuts as the run it continues.
    const std::vector<std::uint64_t>& rowWork() const { return rowWork_; }
    static constexpr std::uint64_t kTouchWork = 1;
    /// The rows cut into blocks of about equal expected work (rowWork), about rowsPerBlock rows
    /// each; fewer and larger where the particles' order is so scattered that the halos would
    /// hold more loads than there are particles. A function of the list alone, never of the
    /// thread count, and rebuilt with it (a restart reproduces it).
    const std::vector<RowBlock>& rowBlocks() const { return blocks_; }
    /// Loads (Vec3) the halos of all blocks hold together.
    std::size_t haloSize() const { return haloSize_; }
    /// Target rows per block: small enough that threads taking blocks in turn stay balanced,
    /// large enough that a block's halo is small beside its rows (particles sorted by place
    /// reach one cell layer ahead). Changes take effect at the next build.
    std::size_t rowsPerBlock = 512;
    static constexpr std::size_t kMaxBlocks = 1024;
    std::vector<ContactHistory>& history() { return history_; }
    /// Per pair, what the narrow phase keeps between steps (its last direction, the warm start
    /// of the next step, and how long the pair is known to stay apart). Empty unless some
    /// particle is not a sphere. Carried across rebuilds and restarts with the history, so a
    /// restarted run continues bit for bit.
    std::vector<NarrowPhaseHint>& contactHints() { return hint_; }
    /// The clock the hints' clearUntil refer to: a running bound on how far any two bodies can
    /// have moved towards each other (the sweep advances it every step; see PairSweep::travel).
    double& hintTravel() { return hintTravel_; }
    double hintTravel() const { return hintTravel_; }
    const std::vector<Vec3>& referencePositions() const { return xRef_; }
    double skin() const { return skin_; }

    /// Histories of touching pairs and narrow-phase directions, by id (for restarts).
    /// `hints`, if given, gets the narrow-phase hint of each (direction from a into b), in the
    /// same order; it stays empty when every particle is a sphere.
    std::vector<SavedContact> saveContacts(const ParticleStore& p,
                                           std::vector<NarrowPhaseHint>* hints = nullptr) const;
    /// Puts saved histories back onto the current pairs.
    void restoreContacts(const ParticleStore& p, const std::vector<SavedContact>& saved,
                         const std::vector<NarrowPhaseHint>& hints = {});

  private:
    void buildPairs(const ParticleStore& p, const std::vector<Vec3>& pos, int threads);
    void cutBlocks(std::size_t rows);
    /// Moves the history of pairs of the old list onto the same pairs of the new one.
    void carryHistory(const ParticleStore& p, const std::vector<std::uint32_t>& oldOffset,
                      const std::vector<std::uint32_t>& oldNeighbour,
                      const std::vector<ContactHistory>& oldHistory,
                      const std::vector<NarrowPhaseHint>& oldHints,
                      const std::vector<ParticleId>& oldIds, int threads);

    std::vector<std::uint32_t> offset_;
    std::vector<std::uint32_t> neighbour_;
    std::vector<std::uint64_t> rowWork_;
    std::vector<RowBlock> blocks_;
    std::size_t haloSize_ = 0;
    std::vector<ContactHistory> history_;
    std::vector<NarrowPhaseHint> hint_;
    double hintTravel_ = 0.0;
    std::vector<Vec3> xRef_;
    std::vector<ParticleId> idOf_; ///< ids at the last build, to re-key history
    double skin_ = 0.0;
    std::size_t builds_ = 0;

    std::vector<std::uint32_t> nearOffset_, nearSlot_, nearNeighbour_;
    std::vector<Vec3> xNear_; ///< positions when the near list was drawn
    double nearSkin_ = -1.0;
    std::size_t nearBuild_ = 0; ///< builds_ when it was drawn
    std::size_t nearDraws_ = 0;

    // scratch kept between builds so a rebuild allocates nothing once warm
    std::vector<int> level_;
    std::vector<std::uint32_t> cellStart_, cellItems_;
    std::vector<std::vector<std::uint32_t>> partNeighbours_; ///< per thread, during a build
};

} // namespace dem
