// 'cylinder': the inside of a drum from 'base' along 'axis' (radius, length, capped ends;
// walls/PrimitiveWalls.hpp). It may only turn about its own axis (static or rotation), which
// leaves its shape in place; it has a critical speed.
#include "case/WallTypeTable.hpp"
#include "io/DictKeys.hpp"
#include "walls/PrimitiveWalls.hpp"

namespace dem {

void readCylinderWall(const WallInput& in) {
    const Dict& w = in.dict;
    const Vec3 base = w.getVec3("base");
    const Vec3 axis = getDirection(w, "axis");
    const double radius = w.getPositive("radius");
    const double length = w.getPositive("length");
    const bool capped = w.getBool("capped", true);
    const Motion m = in.motion(base, axis.normalized(), radius, true);
    in.sim.walls.push_back(std::make_unique<CylinderWall>(in.name, in.material, m, base, axis,
                                                          radius, length, capped));
}

} // namespace dem
