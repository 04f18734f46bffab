// 'hopper': a conical or wedge hopper with an optional bin above it
// (geometry/HopperGeometry.hpp); its outlet and top are open by design.
#include "case/ParticleBudget.hpp"
#include "case/WallTypeTable.hpp"
#include "geometry/HopperGeometry.hpp"
#include "io/Dict.hpp"

#include <algorithm>

namespace dem {

void readHopperWall(const WallInput& in) {
    const Dict& w = in.dict;
    HopperSpec h;
    const std::string shape = w.getChoice("shape", {"conical", "wedge"});
    h.kind = shape == "conical" ? HopperSpec::Kind::Conical : HopperSpec::Kind::Wedge;
    h.outlet = w.getVec3("outlet", Vec3::Zero());
    if (h.kind == HopperSpec::Kind::Conical) {
        h.outletSize = w.getPositive("outletDiameter");
    } else {
        h.outletSize = w.getPositive("outletWidth");
        h.length = w.getPositive("length");
    }
    h.halfAngle = w.getInRange("halfAngle", 1.0, 85.0);
    h.height = w.getPositive("height");
    h.binHeight = w.getNonNegative("binHeight", 0.0);
    h.segments = static_cast<int>(std::clamp(w.getInt("segments", 64), 0L, 1L << 30));
    if (h.segments < 12) w.fail("segments", "at least 12 facets around the hopper");
    TriangleBudget::check(w, "segments", 8.0 * h.segments, "its facets would make about");
    // the walls are sliced up (and a wedge along) its height too: a tall or long one counts
    TriangleBudget::check(w, h.kind == HopperSpec::Kind::Wedge ? "length" : "height",
                          hopperTriangleEstimate(h),
                          "its walls (facets as tall as they are wide) would make about");
    const Motion m = in.motion(h.outlet, Vec3::UnitZ());
    in.addMesh(hopperTriangles(h), m, true);
}

} // namespace dem
