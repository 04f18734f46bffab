// 'plane': an infinite plane through 'point' with unit 'normal' towards the particles
// (walls/PrimitiveWalls.hpp); any motion.
#include "case/WallTypeTable.hpp"
#include "io/DictKeys.hpp"
#include "walls/PrimitiveWalls.hpp"

namespace dem {

void readPlaneWall(const WallInput& in) {
    const Vec3 pt = in.dict.getVec3("point");
    const Vec3 n = getDirection(in.dict, "normal");
    const Motion m = in.motion(pt, Vec3::UnitZ());
    in.sim.walls.push_back(std::make_unique<PlaneWall>(in.name, in.material, m, pt, n));
}

} // namespace dem
