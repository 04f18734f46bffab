// 'chute': an inclined chute with optional side walls (geometry/ChuteGeometry.hpp); open at
// its ends by design.
#include "case/ParticleBudget.hpp"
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
    const double cell = ch.cell > 0 ? ch.cell : ch.width / 10.0;
    TriangleBudget::check(w, ch.cell > 0 ? "cell" : "width",
                          2 * (ch.length / cell + 1) * ((ch.width + 2 * ch.sideHeight) / cell + 3),
                          "cells of this size make about");
    const Motion m = in.motion(ch.origin, Vec3::UnitZ());
    in.addMesh(chuteTriangles(ch), m, true);
}

} // namespace dem
