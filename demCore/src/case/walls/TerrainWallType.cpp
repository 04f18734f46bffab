// 'terrain': a height map read from a file (a grid of heights, geometry/ChuteGeometry.hpp's
// readHeightGrid) at 'origin' with 'spacing' dx or [dx, dy]; open at its edges by design.
#include "case/WallTypeTable.hpp"
#include "core/Error.hpp"
#include "geometry/ChuteGeometry.hpp"
#include "io/DictKeys.hpp"

namespace dem {

void readTerrainWall(const WallInput& in) {
    const Dict& w = in.dict;
    const std::filesystem::path f = casePath(w, "file", in.caseDir);
    std::vector<std::vector<double>> z;
    try {
        z = readHeightGrid(f);
    } catch (const CaseError& e) {
        w.fail("file", std::string("a grid of heights: ") + e.what());
    }
    const Vec3 o = w.getVec3("origin", Vec3::Zero());
    // spacing: one number, or [dx, dy]
    double dx = 0, dy = 0;
    if (w.isList("spacing")) {
        const std::vector<double> sp = w.getDoubleList("spacing");
        if (sp.size() == 2) dx = sp[0], dy = sp[1];
    } else {
        dx = dy = w.getDouble("spacing");
    }
    if (!(dx > 0 && dy > 0)) w.fail("spacing", "a positive grid spacing (dx, or [dx, dy])");
    for (auto& row : z)
        for (double& h : row)
            h += o.z();
    const Motion m = in.motion(o, Vec3::UnitZ());
    in.addMesh(terrainTriangles(z, o.x(), o.y(), dx, dy), m, true);
}

} // namespace dem
