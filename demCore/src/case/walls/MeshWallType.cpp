// 'mesh': a triangle mesh read from an STL file (ASCII or binary), with an optional
// 'transform' (scale, then rotate {axis, angle in degrees} about the origin, then translate);
// any motion.
#include "case/WallTypeTable.hpp"
#include "core/Error.hpp"
#include "io/DictKeys.hpp"

#include <Eigen/Geometry>

namespace dem {

namespace {

void applyTransform(const Dict& w, std::vector<Triangle>& tris) {
    if (!w.has("transform")) return;
    const Dict t = w.sub("transform");
    const Vec3 scale = getScalarOrVec3(t, "scale", Vec3::Ones());
    if (!(scale.minCoeff() > 0)) t.fail("scale", "positive factors");
    Mat3 R = Mat3::Identity();
    if (t.has("rotate")) {
        const Dict r = t.sub("rotate");
        const Vec3 axis = getDirection(r, "axis");
        R = Eigen::AngleAxisd(r.getDouble("angle") * kPi / 180.0, axis.normalized())
                .toRotationMatrix();
        r.rejectUnknown();
    }
    const Vec3 shift = t.getVec3("translate", Vec3::Zero());
    t.rejectUnknown();
    for (Triangle& tri : tris)
        for (Vec3& v : tri)
            v = R * v.cwiseProduct(scale) + shift;
}

} // namespace

void readMeshWall(const WallInput& in) {
    const Dict& w = in.dict;
    const std::filesystem::path f = casePath(w, "file", in.caseDir);
    std::vector<Triangle> tris;
    try {
        tris = readStl(f);
    } catch (const CaseError& e) {
        w.fail("file", std::string("an STL file (ASCII or binary): ") + e.what());
    }
    applyTransform(w, tris);
    const Motion m = in.motion(Vec3::Zero(), Vec3::UnitZ());
    in.addMesh(std::move(tris), m);
}

} // namespace dem
