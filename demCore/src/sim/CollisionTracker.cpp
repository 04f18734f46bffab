#include "sim/CollisionTracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace dem {

namespace {
void sortCollisions(std::vector<Collision>& v, std::size_t from) {
    std::sort(v.begin() + static_cast<std::ptrdiff_t>(from), v.end(),
              [](const Collision& x, const Collision& y) {
                  return std::tie(x.idI, x.idJ, x.wall) < std::tie(y.idI, y.idJ, y.wall);
              });
}
} // namespace

void CollisionTracker::add(const std::vector<ContactEvent>& events, const ParticleStore& p,
                           double t, double dt, std::uint64_t step, std::vector<Collision>& ended) {
    for (const ContactEvent& e : events) {
        const bool flip = e.wall < 0 && e.idJ < e.idI;
        const Key key{flip ? e.idJ : e.idI, flip ? e.idI : e.idJ, e.wall};
        auto [it, fresh] = open_.try_emplace(key);
        Open& o = it->second;
        Collision& c = o.c;
        if (fresh) {
            c.idI = key.a, c.idJ = key.b, c.wall = e.wall;
            c.facet = e.facet;
            c.materialI = flip ? e.materialJ : e.materialI;
            c.materialJ = flip ? e.materialI : e.materialJ;
            c.start = t;
            // the approach speed before the contact acted: the first step's closing half kick
            // already took half of its normal force's impulse off it
            const double undo =
                e.effectiveMass > 0.0 ? 0.5 * dt * e.normalForce() / e.effectiveMass : 0.0;
            c.impactSpeed = std::max(0.0, -e.normalSpeed() + undo);
            c.effectiveMass = e.effectiveMass;
            const std::size_t a = flip ? static_cast<std::size_t>(e.j) : e.i;
            c.massI = p.mass[a];
            c.diameterI = 2.0 * p.equivalentRadius(a);
            if (e.wall < 0) {
                const std::size_t b = flip ? e.i : static_cast<std::size_t>(e.j);
                c.massJ = p.mass[b];
                c.diameterJ = 2.0 * p.equivalentRadius(b);
            }
            c.tangentialSpeed = e.tangentialVelocity().norm();
            c.firstPoint = e.point;
        }
        if (fresh || o.lastStep != step) {
            o.lastStep = step;
            o.stepNormalForce = 0.0;
            ++c.steps;
            c.end = t;
        }
        const double fn = e.normalForce();
        o.stepNormalForce += fn;
        c.peakNormalForce = std::max(c.peakNormalForce, o.stepNormalForce);
        c.normalImpulse += dt * fn;
        c.normalDamping += e.normalDampingEnergy(dt);
        c.tangentialDamping += e.tangentialDampingEnergy(dt);
        c.friction += e.frictionEnergy(dt);
        c.rolling += e.rollingEnergy(dt);
    }
    const std::size_t from = ended.size();
    for (auto it = open_.begin(); it != open_.end();) {
        if (it->second.lastStep != step) {
            ended.push_back(it->second.c);
            it = open_.erase(it);
        } else {
            ++it;
        }
    }
    sortCollisions(ended, from);
}

std::vector<CollisionTracker::OpenCollision> CollisionTracker::saveOpen() const {
    std::vector<OpenCollision> out;
    out.reserve(open_.size());
    for (const auto& [key, o] : open_)
        out.push_back({o.c, o.lastStep, o.stepNormalForce});
    std::sort(out.begin(), out.end(), [](const OpenCollision& x, const OpenCollision& y) {
        return std::tie(x.collision.idI, x.collision.idJ, x.collision.wall) <
               std::tie(y.collision.idI, y.collision.idJ, y.collision.wall);
    });
    return out;
}

void CollisionTracker::loadOpen(const std::vector<OpenCollision>& open) {
    open_.clear();
    for (const OpenCollision& o : open) {
        // the key as add() makes it: the collision holds the smaller id of a pair first
        Open& slot = open_[Key{o.collision.idI, o.collision.idJ, o.collision.wall}];
        slot.c = o.collision;
        slot.lastStep = o.lastStep;
        slot.stepNormalForce = o.stepNormalForce;
    }
}

void CollisionTracker::closeAll(std::vector<Collision>& ended) {
    const std::size_t from = ended.size();
    for (const auto& [key, o] : open_)
        ended.push_back(o.c);
    open_.clear();
    sortCollisions(ended, from);
}

} // namespace dem
