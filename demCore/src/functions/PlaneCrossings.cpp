#include "functions/PlaneCrossings.hpp"

#include "io/Dict.hpp"
#include "particles/ParticleStore.hpp"

namespace dem {

SamplingPlane SamplingPlane::read(const Dict& d) {
    SamplingPlane s;
    s.point = d.getVec3("point");
    s.normal = d.getVec3("normal");
    if (!(s.normal.norm() > 0.0)) d.fail("normal", "a non-zero vector");
    s.normal.normalize();
    s.radius = d.getPositive("radius", s.radius);
    d.rejectUnknown({"point", "normal", "radius"});
    return s;
}

void PlaneCrossings::update(const ParticleStore& p, std::vector<Crossing>& out) {
    if (side_.size() < static_cast<std::size_t>(p.nextId()))
        side_.resize(static_cast<std::size_t>(p.nextId()), 0);
    for (std::size_t k = 0; k < p.nOwned(); ++k) {
        const std::int8_t now = plane_.side(p.x[k]) > 0.0 ? 1 : -1;
        std::int8_t& was = side_[static_cast<std::size_t>(p.id[k])];
        if (was != 0 && was != now && plane_.within(p.x[k]))
            out.push_back({k, static_cast<int>(now)});
        was = now;
    }
}

} // namespace dem
