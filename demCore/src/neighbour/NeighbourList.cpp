#include "neighbour/NeighbourList.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace dem {

namespace {

struct PairKey {
    ParticleId a, b;
    bool operator<(const PairKey& o) const { return a < o.a || (a == o.a && b < o.b); }
};
PairKey makeKey(ParticleId x, ParticleId y) {
    return x < y ? PairKey{x, y} : PairKey{y, x};
}

/// History is directional (the tangential spring is i's displacement relative to j). Stored by
/// id it is kept in the orientation (smaller id, larger id); a pair listed the other way round
/// (after a re-order or a rebuild) sees it reversed.
ContactHistory oriented(ContactHistory h, ParticleId idI, ParticleId idJ) {
    if (idI > idJ) h.tangentialSpring = -h.tangentialSpring;
    return h;
}

constexpr std::uint32_t kNone = ~std::uint32_t(0);

/// One level of the grid hierarchy.
struct Level {
    double h = 0.0;    ///< cell size
    double rMax = 0.0; ///< largest radius binned here
    long nx = 0, ny = 0, nz = 0;
    std::size_t cellBase = 0; ///< offset of this level's cells in the shared arrays
    std::size_t count = 0;
};

} // namespace

void NeighbourList::build(const ParticleStore& p, double skin, int threads) {
    buildFrom(p, p.x, skin, threads);
}

void NeighbourList::buildFrom(const ParticleStore& p, const std::vector<Vec3>& refPositions,
                              double skin, int threads) {
    // the old list stays alive until its history has moved onto the new one
    std::vector<std::uint32_t> oldOffset, oldNeighbour;
    std::vector<ContactHistory> oldHistory;
    std::vector<NarrowPhaseHint> oldHints;
    std::vector<ParticleId> oldIds;
    oldOffset.swap(offset_);
    oldNeighbour.swap(neighbour_);
    oldHistory.swap(history_);
    oldHints.swap(hint_);
    oldIds.swap(idOf_);
    neighbour_.reserve(oldNeighbour.size() + oldNeighbour.size() / 8);
    skin_ = skin;
    xRef_ = refPositions;
    buildPairs(p, refPositions, threads);
    history_.assign(neighbour_.size(), ContactHistory{});
    // contact directions only where the narrow phase needs them (some particle is not a sphere)
    if (!p.shapes.empty()) hint_.assign(neighbour_.size(), NarrowPhaseHint{});
    if (!oldHistory.empty())
        carryHistory(p, oldOffset, oldNeighbour, oldHistory, oldHints, oldIds, threads);
    idOf_ = p.id;
    ++builds_;
}

void NeighbourList::carryHistory(const ParticleStore& p,
                                 const std::vector<std::uint32_t>& oldOffset,
                                 const std::vector<std::uint32_t>& oldNeighbour,
                                 const std::vector<ContactHistory>& oldHistory,
                                 const std::vector<NarrowPhaseHint>& oldHints,
                                 const std::vector<ParticleId>& oldIds, int threads) {
    // Where each particle was in the old list: the same place unless particles were re-ordered,
    // added or removed since; then found by id.
    const std::size_t n = p.size();
    std::vector<std::uint32_t> oldIndex(n, kNone);
    if (oldIds == p.id) {
        for (std::size_t i = 0; i < n; ++i)
            oldIndex[i] = static_cast<std::uint32_t>(i);
    } else {
        std::vector<std::pair<ParticleId, std::uint32_t>> byId(oldIds.size());
        for (std::size_t k = 0; k < oldIds.size(); ++k)
            byId[k] = {oldIds[k], static_cast<std::uint32_t>(k)};
        std::sort(byId.begin(), byId.end());
        for (std::size_t i = 0; i < n; ++i) {
            const auto it = std::lower_bound(byId.begin(), byId.end(),
                                             std::make_pair(p.id[i], std::uint32_t(0)));
            if (it != byId.end() && it->first == p.id[i]) oldIndex[i] = it->second;
        }
    }
    const std::size_t oldRows = oldOffset.empty() ? 0 : oldOffset.size() - 1;
    // the old pair (a, b) sits in row a or row b of the half list; rows are short
    auto find = [&](std::uint32_t row, std::uint32_t other) -> std::uint32_t {
        if (row >= oldRows) return kNone;
        for (std::uint32_t k = oldOffset[row]; k < oldOffset[row + 1]; ++k)
            if (oldNeighbour[k] == other) return k;
        return kNone;
    };
    const bool hints = !hint_.empty() && oldHints.size() == oldHistory.size();
    // each row's pairs are written by the thread that has the row
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t oi = oldIndex[i];
        if (oi == kNone) continue;
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
            const std::uint32_t oj = oldIndex[neighbour_[k]];
            if (oj == kNone) continue;
            if (const std::uint32_t h = find(oi, oj); h != kNone) {
                history_[k] = oldHistory[h];
                if (hints) hint_[k] = oldHints[h];
            } else if (const std::uint32_t r = find(oj, oi); r != kNone) {
                // listed the other way round: both are directed quantities
                history_[k].tangentialSpring = -oldHistory[r].tangentialSpring;
                history_[k].damping = oldHistory[r].damping;
                if (hints) hint_[k] = oldHints[r].reversed();
            }
        }
    }
}

void NeighbourList::buildPairs(const ParticleStore& p, const std::vector<Vec3>& pos, int threads) {
    const std::size_t n = p.size();
    offset_.assign(n + 1, 0);
    rowWork_.assign(n + 1, 0);
    neighbour_.clear();
    blocks_.clear();
    haloSize_ = 0;
    if (n == 0) return;

    Vec3 lo = pos[0], hi = pos[0];
    double rMin = p.radius[0], rMax = p.radius[0];
    for (std::size_t i = 1; i < n; ++i) {
        lo = lo.cwiseMin(pos[i]);
        hi = hi.cwiseMax(pos[i]);
        rMin = std::min(rMin, p.radius[i]);
        rMax = std::max(rMax, p.radius[i]);
    }
    const double h0 = 2.0 * rMin + skin_;
    auto levelFor = [&](double r) {
        const double need = (2.0 * r + skin_) / h0;
        int L = 0;
        double h = 1.0;
        while (h < need * (1.0 - 1e-12))
            h *= 2.0, ++L;
        return L;
    };
    const int nLevels = levelFor(rMax) + 1;
    std::vector<Level> levels(nLevels);
    level_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int L = levelFor(p.radius[i]);
        level_[i] = L;
        levels[L].rMax = std::max(levels[L].rMax, p.radius[i]);
        ++levels[L].count;
    }
    const Vec3 ext = hi - lo;
    // the caller stops a run at its first non-finite position (needsRebuild); a cell size
    // from NaN or infinity would never converge below
    if (!ext.allFinite() || !(h0 > 0))
        throw RunError("neighbour list: particle positions or radii are not finite numbers");
    std::size_t totalCells = 0;
    for (int L = 0; L < nLevels; ++L) {
        Level& lv = levels[L];
        lv.h = h0 * std::ldexp(1.0, L);
        if (lv.count == 0) continue;
        // a sparse level in a large domain would need many empty cells: coarsen it instead
        // counted in doubles first: a particle flung far (a blow-up, a corrupt restart) makes
        // the extent too large for a cell count in integers
        for (;;) {
            const double nx = std::floor(ext.x() / lv.h) + 1, ny = std::floor(ext.y() / lv.h) + 1,
                         nz = std::floor(ext.z() / lv.h) + 1;
            if (nx * ny * nz <= 4.0 * lv.count + 64.0) {
                lv.nx = static_cast<long>(nx), lv.ny = static_cast<long>(ny);
                lv.nz = static_cast<long>(nz);
                break;
            }
            lv.h *= 2.0;
        }
        lv.cellBase = totalCells;
        totalCells += static_cast<std::size_t>(lv.nx * lv.ny * lv.nz);
    }

    auto cellOf = [&](const Level& lv, const Vec3& x) {
        long cx = std::clamp(static_cast<long>((x.x() - lo.x()) / lv.h), 0L, lv.nx - 1);
        long cy = std::clamp(static_cast<long>((x.y() - lo.y()) / lv.h), 0L, lv.ny - 1);
        long cz = std::clamp(static_cast<long>((x.z() - lo.z()) / lv.h), 0L, lv.nz - 1);
        return lv.cellBase + static_cast<std::size_t>((cz * lv.ny + cy) * lv.nx + cx);
    };

    // counting sort of particles into cells
    cellStart_.assign(totalCells + 1, 0);
    std::vector<std::uint32_t> cellOfParticle(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t c = cellOf(levels[level_[i]], pos[i]);
        cellOfParticle[i] = static_cast<std::uint32_t>(c);
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < totalCells; ++c)
        cellStart_[c + 1] += cellStart_[c];
    cellItems_.resize(n);
    {
        std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            cellItems_[fill[cellOfParticle[i]]++] = i;
    }

    // The search, each thread over one contiguous range of rows into its own list; a row's
    // count goes into offset_[i + 1] and its touching pairs into rowWork_[i + 1], summed after.
    const int nt = std::max(1, std::min<int>(threads, static_cast<int>(n / 1024) + 1));
    partNeighbours_.resize(static_cast<std::size_t>(nt));
#pragma omp parallel num_threads(nt)
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t i0 = n * t / static_cast<std::size_t>(nt);
        const std::size_t i1 = n * (t + 1) / static_cast<std::size_t>(nt);
        // one thread fills the list itself (no second copy of it in memory)
        std::vector<std::uint32_t>& out = nt == 1 ? neighbour_ : partNeighbours_[t];
        out.clear();
        for (std::size_t i = i0; i < i1; ++i) {
            const std::size_t before = out.size();
            const Vec3& xi = pos[i];
            const double ri = p.radius[i];
            std::uint64_t touching = 0;
            for (int L = level_[i]; L < nLevels; ++L) {
                const Level& lv = levels[L];
                if (lv.count == 0) continue;
                const double reach = ri + lv.rMax + skin_;
                const long x0 =
                    std::max(0L, static_cast<long>(std::floor((xi.x() - reach - lo.x()) / lv.h)));
                const long x1 = std::min(
                    lv.nx - 1, static_cast<long>(std::floor((xi.x() + reach - lo.x()) / lv.h)));
                const long y0 =
                    std::max(0L, static_cast<long>(std::floor((xi.y() - reach - lo.y()) / lv.h)));
                const long y1 = std::min(
                    lv.ny - 1, static_cast<long>(std::floor((xi.y() + reach - lo.y()) / lv.h)));
                const long z0 =
                    std::max(0L, static_cast<long>(std::floor((xi.z() - reach - lo.z()) / lv.h)));
                const long z1 = std::min(
                    lv.nz - 1, static_cast<long>(std::floor((xi.z() + reach - lo.z()) / lv.h)));
                const bool sameLevel = (L == level_[i]);
                for (long cz = z0; cz <= z1; ++cz)
                    for (long cy = y0; cy <= y1; ++cy)
                        for (long cx = x0; cx <= x1; ++cx) {
                            const std::size_t c = lv.cellBase + static_cast<std::size_t>(
                                                                    (cz * lv.ny + cy) * lv.nx + cx);
                            for (std::uint32_t k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
                                const std::uint32_t j = cellItems_[k];
                                if (sameLevel && j <= i) continue;
                                const double rs = ri + p.radius[j], cut = rs + skin_;
                                const double d2 = (pos[j] - xi).squaredNorm();
                                if (d2 < cut * cut) {
                                    out.push_back(j);
                                    touching += d2 < rs * rs;
                                }
                            }
                        }
            }
            offset_[i + 1] = static_cast<std::uint32_t>(out.size() - before);
            rowWork_[i + 1] = touching;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t count = offset_[i + 1];
        offset_[i + 1] = offset_[i] + count;
        rowWork_[i + 1] = rowWork_[i] + count + kTouchWork * rowWork_[i + 1];
    }
    if (nt == 1) {
        cutBlocks(n);
        return;
    }
    neighbour_.resize(offset_[n]);
#pragma omp parallel for schedule(static, 1) num_threads(nt)
    for (int t = 0; t < nt; ++t) {
        const std::size_t i0 = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
        std::copy(partNeighbours_[static_cast<std::size_t>(t)].begin(),
                  partNeighbours_[static_cast<std::size_t>(t)].end(),
                  neighbour_.begin() + offset_[i0]);
    }

    cutBlocks(n);
}

void NeighbourList::cutBlocks(std::size_t rows) {
    blocks_.clear();
    haloSize_ = 0;
    if (rows == 0) return;
    std::size_t nb =
        std::clamp<std::size_t>(rows / std::max<std::size_t>(1, rowsPerBlock), 1, kMaxBlocks);
    const std::uint64_t total = rowWork_[rows];
    for (;;) {
        blocks_.clear();
        std::size_t halo = 0, begin = 0;
        for (std::size_t u = 1; u <= nb; ++u) {
            // the first row at which the work done reaches u/nb of the whole
            std::size_t end = u == nb
                                  ? rows
                                  : static_cast<std::size_t>(
                                        std::lower_bound(rowWork_.begin(), rowWork_.begin() + rows,
                                                         total * u / nb) -
                                        rowWork_.begin());
            end = std::max(end, begin);
            if (end == begin) continue;
            RowBlock b;
            b.begin = static_cast<std::uint32_t>(begin);
            b.end = static_cast<std::uint32_t>(end);
            std::uint32_t lo = b.begin, hi = b.end;
            for (std::uint32_t k = offset_[begin]; k < offset_[end]; ++k) {
                lo = std::min(lo, neighbour_[k]);
                hi = std::max(hi, neighbour_[k] + 1);
            }
            b.lo = lo;
            b.hi = hi;
            b.halo = halo;
            halo += (b.begin - lo) + (hi - b.end);
            blocks_.push_back(b);
            begin = end;
        }
        // sorted by place, a block's halo is about one cell layer; scattered, it can be most
        // of the particles, and fewer blocks keep the buffers bounded
        if (halo <= rows || nb == 1) {
            haloSize_ = halo;
            return;
        }
        nb = (nb + 1) / 2;
    }
}

bool NeighbourList::needsRebuild(const ParticleStore& p, int threads, bool* nonFinite) const {
    const std::size_t n = p.size();
    const Vec3* x = p.x.data();
    if (xRef_.size() != n) {
        if (nonFinite) {
            bool bad = false;
            for (std::size_t i = 0; i < n; ++i)
                bad |= !x[i].allFinite();
            *nonFinite = bad;
        }
        return true;
    }
    const double lim2 = 0.25 * skin_ * skin_;
    const Vec3* ref = xRef_.data();
    // the largest travel, not an early exit: rebuilds are rare, so the whole pass is the
    // common case, and a max vectorises where a break does not. A position that is not finite
    // makes its travel NaN or infinite, which max passes over: counted apart (no finite travel
    // exceeds 1e300 m^2)
    double most = 0.0;
    int bad = 0;
    // clang-format off
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : most) reduction(| : bad)
    // clang-format on
    for (std::size_t i = 0; i < n; ++i) {
        const double d2 = (x[i] - ref[i]).squaredNorm();
        most = std::max(most, d2);
        bad |= static_cast<int>(!(d2 <= 1e300));
    }
    if (nonFinite) *nonFinite = bad != 0;
    return most > lim2;
}

void NeighbourList::refreshNear(const ParticleStore& p, double nearSkin, int threads) {
    const std::size_t n = p.size();
    const Vec3* x = p.x.data();
    bool stale = nearBuild_ != builds_ || nearSkin != nearSkin_ || xNear_.size() != n ||
                 offset_.size() != n + 1;
    if (!stale) {
        const Vec3* ref = xNear_.data();
        double most = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : most)
        for (std::size_t i = 0; i < n; ++i)
            most = std::max(most, (x[i] - ref[i]).squaredNorm());
        // NaN passes over max: the step's own check (needsRebuild) stops such a run
        stale = most > 0.25 * nearSkin * nearSkin;
    }
    if (!stale || offset_.size() != n + 1) return;
    const double* rad = p.radius.data();
    auto near = [&](std::size_t i, std::uint32_t j) {
        const double rs = rad[i] + rad[j] + nearSkin;
        return (x[i] - x[j]).squaredNorm() < rs * rs;
    };
    // count, sum, fill: the same list on any number of threads
    nearOffset_.assign(n + 1, 0);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t c = 0;
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k)
            c += near(i, neighbour_[k]);
        nearOffset_[i + 1] = c;
    }
    for (std::size_t i = 0; i < n; ++i)
        nearOffset_[i + 1] += nearOffset_[i];
    nearSlot_.resize(nearOffset_[n]);
    nearNeighbour_.resize(nearOffset_[n]);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t q = nearOffset_[i];
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
            const std::uint32_t j = neighbour_[k];
            if (near(i, j)) {
                nearSlot_[q] = k;
                nearNeighbour_[q++] = j;
            } else {
                // apart, and staying apart until the next draw: as the pair loop does for a
                // pair it finds apart (a multiply, as there)
                history_[k].tangentialSpring *= 0.0;
            }
        }
    }
    xNear_.assign(x, x + n);
    nearSkin_ = nearSkin;
    nearBuild_ = builds_;
    ++nearDraws_;
}

std::vector<SavedContact> NeighbourList::saveContacts(const ParticleStore& p,
                                                      std::vector<NarrowPhaseHint>* hints) const {
    std::vector<SavedContact> out;
    const bool withHints = hint_.size() == history_.size() && !hint_.empty();
    if (hints) hints->clear();
    for (std::size_t i = 0; i + 1 < offset_.size(); ++i)
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
            const bool hinted = withHints && !hint_[k].empty();
            if (!history_[k].carriesState() && !hinted) continue;
            const ParticleId a = p.id[i], b = p.id[neighbour_[k]];
            const PairKey key = makeKey(a, b);
            out.push_back({key.a, key.b, oriented(history_[k], a, b)});
            if (hints && withHints) hints->push_back(a < b ? hint_[k] : hint_[k].reversed());
        }
    return out;
}

void NeighbourList::restoreContacts(const ParticleStore& p, const std::vector<SavedContact>& saved,
                                    const std::vector<NarrowPhaseHint>& hints) {
    // saved index by key; the hint of saved[s] is hints[s] when there are hints
    std::vector<std::pair<PairKey, std::size_t>> byKey;
    byKey.reserve(saved.size());
    for (std::size_t c = 0; c < saved.size(); ++c)
        byKey.push_back({makeKey(saved[c].a, saved[c].b), c});
    std::sort(byKey.begin(), byKey.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    const bool withHints = hint_.size() == history_.size() && hints.size() == saved.size();
    for (std::size_t i = 0; i + 1 < offset_.size(); ++i)
        for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) {
            const PairKey key = makeKey(p.id[i], p.id[neighbour_[k]]);
            const auto it =
                std::lower_bound(byKey.begin(), byKey.end(), key,
                                 [](const auto& x, const PairKey& y) { return x.first < y; });
            const bool found = it != byKey.end() && !(key < it->first);
            const ParticleId a = p.id[i], b = p.id[neighbour_[k]];
            history_[k] = found ? oriented(saved[it->second].history, a, b) : ContactHistory{};
            if (withHints) {
                const NarrowPhaseHint h = found ? hints[it->second] : NarrowPhaseHint{};
                hint_[k] = a < b ? h : h.reversed();
            }
        }
}

} // namespace dem
