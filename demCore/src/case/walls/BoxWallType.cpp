// 'box': the inside of an axis-aligned box from 'min' to 'max' (walls/PrimitiveWalls.hpp); it
// does not move.
#include "case/WallTypeTable.hpp"
#include "io/Dict.hpp"
#include "walls/PrimitiveWalls.hpp"

namespace dem {

void readBoxWall(const WallInput& in) {
    const Vec3 lo = in.dict.getVec3("min"), hi = in.dict.getVec3("max");
    if (!((hi - lo).minCoeff() > 0)) in.dict.fail("max", "max > min in every direction");
    in.sim.walls.push_back(std::make_unique<BoxWall>(in.name, in.material, lo, hi));
}

} // namespace dem
