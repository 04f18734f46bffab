// 'mill': a mill shell with end walls and lifters (geometry/MillGeometry.hpp) about 'centre'
// and 'axis'; a drum, so it has a critical speed.
#include "case/ParticleBudget.hpp"
#include "case/WallTypeTable.hpp"
#include "geometry/MillGeometry.hpp"
#include "io/DictKeys.hpp"

#include <algorithm>

namespace dem {

namespace {

MillSpec readMill(const Dict& w) {
    MillSpec m;
    m.diameter = w.getPositive("diameter");
    m.length = w.getPositive("length");
    m.centre = w.getVec3("centre", Vec3::Zero());
    m.axis = getDirection(w, "axis", Vec3::UnitX()).normalized();
    m.endWalls = w.getBool("endWalls", true);
    m.segments = static_cast<int>(std::clamp(w.getInt("segments", 96), 0L, 1L << 30));
    if (m.segments < 12) w.fail("segments", "at least 12 facets around the shell");
    TriangleBudget::check(w, "segments", 8.0 * m.segments, "its facets would make about");
    if (w.has("lifters")) {
        const Dict l = w.sub("lifters");
        m.lifters.count = static_cast<int>(std::clamp(l.getInt("count"), -1L, 1L << 30));
        if (m.lifters.count < 0) l.fail("count", "a number of lifters >= 0");
        TriangleBudget::check(l, "count", 16.0 * m.lifters.count, "its lifters would make about");
        m.lifters.height = l.getPositive("height");
        if (!(m.lifters.height < 0.5 * m.diameter))
            l.fail("height", "a height below the mill's radius");
        m.lifters.topWidth = l.getNonNegative("topWidth", 0.0);
        m.lifters.faceAngle = l.getInRange("faceAngle", -79.0, 79.0, 0.0);
        l.rejectUnknown();
        if (!liftersFit(m))
            l.fail("count", "lifters that fit around the shell (their bases overlap)");
    }
    return m;
}

} // namespace

void readMillWall(const WallInput& in) {
    const MillSpec spec = readMill(in.dict);
    // the shell is sliced along its length too: a long mill of fine facets is what counts
    TriangleBudget::check(in.dict, "length", millTriangleEstimate(spec),
                          "its shell and end walls (facets about pi x diameter / segments "
                          "wide, in slices as long) would make about");
    const Motion m = in.motion(spec.centre, spec.axis, 0.5 * spec.diameter);
    in.addMesh(millTriangles(spec), m);
}

} // namespace dem
