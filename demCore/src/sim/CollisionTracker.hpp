// Follows collisions through the steps: a collision of a pair (or of a particle and a wall)
// starts at the first step it is in contact and ends at the last step before one without the
// contact. Fed with each step's contact events; hands back the collisions that ended, with
// their peak force, impulse and the energy each dissipative part took (sim/ContactEvents.hpp).
#pragma once

#include "particles/ParticleStore.hpp"
#include "sim/ContactEvents.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem {

class CollisionTracker {
  public:
    /// Adds the contacts of the step `step` that ended at time t (length dt), whose particle
    /// indices refer to `p`. Collisions open before it that it did not continue are appended
    /// to `ended`, sorted by (idI, idJ, wall).
    void add(const std::vector<ContactEvent>& events, const ParticleStore& p, double t, double dt,
             std::uint64_t step, std::vector<Collision>& ended);
    /// Ends every open collision now (the end of a run), appending them to `ended` (sorted).
    void closeAll(std::vector<Collision>& ended);
    std::size_t openCount() const { return open_.size(); }

    /// An open collision as a restart keeps it: what it has booked, and its last step.
    struct OpenCollision {
        Collision collision;
        std::uint64_t lastStep = 0;
        double stepNormalForce = 0.0;
    };
    /// The open collisions, sorted by (idI, idJ, wall), and putting them back: a restarted run
    /// goes on following the collisions of the run it continues.
    std::vector<OpenCollision> saveOpen() const;
    void loadOpen(const std::vector<OpenCollision>& open);

  private:
    /// the smaller id first for a pair: a pair is the same collision whichever particle the
    /// loop made i
    struct Key {
        ParticleId a, b;
        std::int32_t wall;
        bool operator==(const Key& o) const { return a == o.a && b == o.b && wall == o.wall; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = static_cast<std::uint64_t>(k.a) * 0x9E3779B97F4A7C15ull;
            h ^= static_cast<std::uint64_t>(k.b) + 0x7F4A7C15ull + (h << 6) + (h >> 2);
            h ^= static_cast<std::uint64_t>(k.wall + 1) * 0xBF58476D1CE4E5B9ull;
            return static_cast<std::size_t>(h);
        }
    };
    struct Open {
        Collision c;
        std::uint64_t lastStep = 0;
        double stepNormalForce = 0.0; ///< summed over the touches of the last step
    };
    std::unordered_map<Key, Open, KeyHash> open_;
};

} // namespace dem
