// 'plate': a flat plate of finite size, as a mesh wall (a gate, a baffle, a deflector, a
// divider): the parallelogram corner + s edgeA + t edgeB, s and t in [0, 1], cut into
// cells x cells pieces of two triangles (finer pieces give finer wall stresses). Both faces
// touch particles; its edges are open by design. Any motion (about its corner by default).
#include "case/WallTypeTable.hpp"
#include "io/DictKeys.hpp"

namespace dem {

void readPlateWall(const WallInput& in) {
    const Dict& w = in.dict;
    const Vec3 corner = w.getVec3("corner");
    const Vec3 a = getDirection(w, "edgeA"), b = getDirection(w, "edgeB");
    if (!(a.cross(b).norm() > 1e-12 * a.norm() * b.norm()))
        w.fail("edgeB", "an edge not parallel to 'edgeA' (the plate would have no area)");
    const long n = w.getInt("cells", 1);
    if (n < 1 || n > 1000) w.fail("cells", "a number of pieces along each edge in [1, 1000]");
    std::vector<Triangle> tris;
    const double h = 1.0 / static_cast<double>(n);
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j) {
            auto at = [&](long s, long t) {
                return Vec3(corner + (static_cast<double>(s) * h) * a +
                            (static_cast<double>(t) * h) * b);
            };
            tris.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            tris.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    const Motion m = in.motion(corner, a.cross(b).normalized());
    in.addMesh(std::move(tris), m, true);
}

} // namespace dem
