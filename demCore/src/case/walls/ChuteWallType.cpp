// 'chute': an inclined chute with optional side walls (geometry/ChuteGeometry.hpp); open at
// its ends by design.
#include "case/WallTypeTable.hpp"
#include "geometry/ChuteGeometry.hpp"
#include "io/Dict.hpp"

namespace dem {

void readChuteWall(const WallInput& in) {
    const Dict& w = in.dict;
    ChuteSpec ch;
    ch.origin = w.getVec3("origin", Vec3::Zero());
    ch.length = w.getPositive("length");
    ch.width = w.getPositive("width");
    ch.angle = w.getInRange("angle", -88.0, 88.0);
    ch.sideHeight = w.getNonNegative("sideHeight", 0.0);
    ch.cell = w.getNonNegative("cell", 0.0);
    const Motion m = in.motion(ch.origin, Vec3::UnitZ());
    in.addMesh(chuteTriangles(ch), m, true);
}

} // namespace dem
