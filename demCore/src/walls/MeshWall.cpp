#include "walls/MeshWall.hpp"

#include "contact/ShapeTriangleContact.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

MeshWall::MeshWall(std::string name, int material, Motion m, TriangleMesh mesh)
    : Wall(std::move(name), material, m), mesh_(std::move(mesh)) {
    for (std::size_t v = 0; v < mesh_.nVertices(); ++v)
        reach_ = std::max(reach_, (mesh_.vertex(v) - motion_.origin).norm());
    moved(0.0);
}

double MeshWall::surfaceSpeedBound() const {
    return motion_.displacementRateAt(time_).norm() +
           std::abs(motion_.angularSpeedAt(time_)) * reach_;
}

void MeshWall::moved(double t) {
    rotation_ = motion_.rotationAt(t);
    centre_ = motion_.centreAt(t);
}

int MeshWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                        double margin) const {
    const double r = p.radius[i];
    // the particle's centre in the mesh's reference frame
    const Vec3 c = motion_.origin + rotation_.transpose() * (p.x[i] - centre_);
    if (!p.isSphere(i) && !(margin > 0.0)) {
        // the true shape (a candidate search judges it by its bounding sphere, below)
        ContactBody body;
        body.x = c;
        body.rotation = rotation_.transpose() * p.q[i].toRotationMatrix();
        body.shape = &p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
        body.radius = r;
        MeshShapeTouch touch[kMaxTouches];
        int n = shapeMeshContacts(mesh_, body, touch, kMaxTouches);
        // faces of a shallow concave fold are one surface: the deepest touch of them only (the
        // touches come deepest first)
        const auto nT = static_cast<std::int32_t>(mesh_.nTriangles());
        int kept = 0;
        for (int k = 0; k < n; ++k) {
            bool merged = false;
            for (int j = 0; j < kept && !merged; ++j)
                merged = touch[k].feature < nT && touch[j].feature < nT &&
                         mesh_.shallowFold(touch[j].feature, touch[k].feature, c);
            if (!merged) touch[kept++] = touch[k];
        }
        n = kept;
        for (int k = 0; k < n; ++k)
            out[k] = {static_cast<std::uint32_t>(i),
                      touch[k].feature,
                      Vec3(rotation_ * touch[k].normal),
                      touch[k].overlap,
                      p.equivalentRadius(i),
                      placed(touch[k].point),
                      touch[k].triangle};
        return n;
    }
    MeshPoint near[kMaxTouches];
    const int n = mesh_.nearestPoints(c, r + margin, near, kMaxTouches);
    int m = 0;
    for (int k = 0; k < n; ++k) {
        const MeshPoint& q = near[k];
        const double overlap = r - q.distance;
        if (!(overlap > -margin)) continue;
        // from the surface to the centre; a centre on the surface takes the face's normal
        Vec3 nRef = q.distance > 0.0 ? Vec3((c - q.point) / q.distance) : q.faceNormal;
        const Vec3 normal = rotation_ * nRef;
        const Vec3 surface = centre_ + rotation_ * (q.point - motion_.origin);
        out[m++] = {static_cast<std::uint32_t>(i),
                    q.feature,
                    normal,
                    overlap,
                    p.equivalentRadius(i),
                    Vec3(surface - 0.5 * overlap * normal),
                    q.triangle};
    }
    return m;
}

Vec3 MeshWall::placed(const Vec3& ref) const {
    return centre_ + rotation_ * (ref - motion_.origin);
}

std::vector<Triangle> MeshWall::placedTriangles() const {
    std::vector<Triangle> out = mesh_.soup();
    for (Triangle& t : out)
        for (Vec3& v : t)
            v = placed(v);
    return out;
}

} // namespace dem
