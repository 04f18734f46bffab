// Which particles crossed a sampling plane between two steps (flow rates, residence times): the
// side of the plane each particle's centre was on at the last look is kept by id, so re-ordering
// and removals do not matter. A crossing counts where the centre is within `radius` of the
// plane's point along the plane (a disc; infinite by default).
#pragma once

#include "core/Types.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace dem {

class Dict;
struct ParticleStore;

struct SamplingPlane {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitZ(); ///< unit: crossings along it count +1
    double radius = std::numeric_limits<double>::infinity();
    /// Reads {point, normal, radius (optional)}.
    static SamplingPlane read(const Dict& d);
    double side(const Vec3& x) const { return (x - point).dot(normal); }
    bool within(const Vec3& x) const {
        const Vec3 r = x - point;
        return (r - r.dot(normal) * normal).squaredNorm() <= radius * radius;
    }
};

class PlaneCrossings {
  public:
    explicit PlaneCrossings(const SamplingPlane& plane) : plane_(plane) {}
    struct Crossing {
        std::size_t index; ///< in the store, this step
        int direction;     ///< +1 along the normal, -1 against it
    };
    /// Appends each owned particle whose centre changed sides since the last call (a particle
    /// seen for the first time only has its side noted).
    void update(const ParticleStore& p, std::vector<Crossing>& out);
    const SamplingPlane& plane() const { return plane_; }

  private:
    SamplingPlane plane_;
    std::vector<std::int8_t> side_; ///< by id: 0 not seen yet, +1 / -1 the side
};

} // namespace dem
