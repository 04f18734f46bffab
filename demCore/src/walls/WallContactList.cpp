#include "walls/WallContactList.hpp"

#include <algorithm>
#include <omp.h>
#include <tuple>

namespace dem {

void WallContactList::build(const ParticleStore& p, const Walls& walls, double skin, int nThreads) {
    std::vector<SavedWallContact> old = saveContacts();
    skin_ = skin;
    anyMoving_ =
        std::any_of(walls.begin(), walls.end(), [](const auto& w) { return w->shapeMoves(); });
    searchAll(p, walls, nThreads);
    restoreContacts(std::move(old));
}

void WallContactList::refreshMoving(const ParticleStore& p, const Walls& walls) {
    if (anyMoving_) searchMoving(p, walls);
}

void WallContactList::searchAll(const ParticleStore& p, const Walls& walls, int nThreads) {
    // Each thread searches one contiguous range of particles into its own lists; joined in
    // thread order they are the serial search's lists, whatever the number of threads.
    const std::size_t n = p.size();
    const int nt = std::max(1, std::min<int>(nThreads, static_cast<int>(n / 256) + 1));
    std::vector<std::vector<WallCandidate>> partCand(static_cast<std::size_t>(nt));
    std::vector<std::vector<NearElement>> partElem(static_cast<std::size_t>(nt));
#pragma omp parallel num_threads(nt)
    {
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t i0 = n * t / static_cast<std::size_t>(nt);
        const std::size_t i1 = n * (t + 1) / static_cast<std::size_t>(nt);
        std::vector<WallCandidate>& out = partCand[t];
        std::vector<NearElement>& elems = partElem[t];
        WallTouch touch[Wall::kMaxTouches];
        for (std::size_t i = i0; i < i1; ++i)
            for (std::size_t w = 0; w < walls.size(); ++w) {
                const Wall& wall = *walls[w];
                const double margin = skin_;
                const std::size_t first = elems.size();
                Vec3 seenAt = Vec3::Zero();
                const int listed = wall.candidateElements(p, i, margin, elems, seenAt);
                if (listed == 0 || (listed < 0 && wall.touchesOf(p, i, touch, margin) == 0))
                    continue;
                WallCandidate nc;
                nc.id = p.id[i];
                nc.particle = static_cast<std::uint32_t>(i);
                nc.wall = static_cast<std::int32_t>(w);
                if (listed > 0) {
                    nc.firstElement = static_cast<std::uint32_t>(first);
                    nc.nElements = static_cast<std::int32_t>(elems.size() - first);
                    nc.seenAt = seenAt;
                }
                out.push_back(nc);
            }
    }
    cand_.clear();
    elements_.clear();
    for (std::size_t t = 0; t < partCand.size(); ++t) {
        const auto shift = static_cast<std::uint32_t>(elements_.size());
        for (WallCandidate& c : partCand[t]) {
            if (c.nElements >= 0) c.firstElement += shift;
            cand_.push_back(c);
        }
        elements_.insert(elements_.end(), partElem[t].begin(), partElem[t].end());
    }
    indexRows();
}

void WallContactList::searchMoving(const ParticleStore& p, const Walls& walls) {
    scratch_.clear();
    std::size_t c = 0; // cursor into the old candidates, which are in (particle, wall) order
    WallTouch touch[Wall::kMaxTouches];
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const auto wi = static_cast<std::int32_t>(w);
            const WallCandidate* old = nullptr;
            while (c < cand_.size() && std::tie(cand_[c].particle, cand_[c].wall) < std::tie(i, wi))
                ++c;
            if (c < cand_.size() && cand_[c].particle == i && cand_[c].wall == wi) old = &cand_[c];
            if (!walls[w]->shapeMoves()) {
                if (old) scratch_.push_back(*old); // its element list stays where it is
                continue;
            }
            if (walls[w]->touchesOf(p, i, touch, 0.0) == 0) continue;
            WallCandidate nc;
            if (old) nc = *old;
            nc.id = p.id[i];
            nc.particle = static_cast<std::uint32_t>(i);
            nc.wall = wi;
            nc.firstElement = 0;
            nc.nElements = -1;
            scratch_.push_back(nc);
        }
    cand_.swap(scratch_);
    indexRows();
}

void WallContactList::indexRows() {
    rowStart_.clear();
    for (std::size_t k = 0; k < cand_.size(); ++k)
        if (k == 0 || cand_[k].particle != cand_[k - 1].particle)
            rowStart_.push_back(static_cast<std::uint32_t>(k));
    rowStart_.push_back(static_cast<std::uint32_t>(cand_.size()));
}

std::vector<SavedWallContact> WallContactList::saveContacts() const {
    std::vector<SavedWallContact> out;
    for (const WallCandidate& c : cand_)
        for (const WallTouchHistory& t : c.touch)
            if (t.element >= 0 && t.history.carriesState())
                out.push_back({c.id, c.wall, t.element, t.history, t.normal});
    return out;
}

void WallContactList::restoreContacts(std::vector<SavedWallContact> saved) {
    auto key = [](const SavedWallContact& s) { return std::make_pair(s.particle, s.wall); };
    std::sort(saved.begin(), saved.end(),
              [&](const SavedWallContact& a, const SavedWallContact& b) {
                  return std::tie(a.particle, a.wall, a.element) <
                         std::tie(b.particle, b.wall, b.element);
              });
    for (WallCandidate& c : cand_) {
        c.touch = {};
        const auto range = std::equal_range(
            saved.begin(), saved.end(), SavedWallContact{c.id, c.wall, 0, {}, Vec3::Zero()},
            [&](const SavedWallContact& a, const SavedWallContact& b) { return key(a) < key(b); });
        int k = 0;
        for (auto it = range.first; it != range.second && k < Wall::kMaxTouches; ++it, ++k)
            c.touch[k] = {it->element, it->history, it->normal};
    }
}

} // namespace dem
