#include "walls/WallContactList.hpp"

#include <algorithm>
#include <tuple>

namespace dem {

void WallContactList::build(const ParticleStore& p, const Walls& walls, double skin) {
    std::vector<SavedWallContact> old = saveContacts();
    skin_ = skin;
    anyMoving_ =
        std::any_of(walls.begin(), walls.end(), [](const auto& w) { return w->shapeMoves(); });
    search(p, walls, false);
    restoreContacts(std::move(old));
}

void WallContactList::refreshMoving(const ParticleStore& p, const Walls& walls) {
    if (anyMoving_) search(p, walls, true);
}

void WallContactList::search(const ParticleStore& p, const Walls& walls, bool movingOnly) {
    scratch_.clear();
    std::size_t c = 0; // cursor into the old candidates, which are in (particle, wall) order
    WallTouch touch[Wall::kMaxTouches];
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const auto wi = static_cast<std::int32_t>(w);
            const WallCandidate* old = nullptr;
            if (movingOnly) {
                while (c < cand_.size() &&
                       std::tie(cand_[c].particle, cand_[c].wall) < std::tie(i, wi))
                    ++c;
                if (c < cand_.size() && cand_[c].particle == i && cand_[c].wall == wi)
                    old = &cand_[c];
                if (!walls[w]->shapeMoves()) {
                    if (old) scratch_.push_back(*old);
                    continue;
                }
            }
            // a moving shape is searched every step, so only its contacts are candidates
            const double margin = movingOnly ? 0.0 : skin_;
            if (walls[w]->touchesOf(p, i, touch, margin) == 0) continue;
            WallCandidate nc;
            if (old) nc = *old;
            nc.id = p.id[i];
            nc.particle = static_cast<std::uint32_t>(i);
            nc.wall = wi;
            scratch_.push_back(nc);
        }
    cand_.swap(scratch_);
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
