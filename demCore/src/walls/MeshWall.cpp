#include "walls/MeshWall.hpp"

#include "core/Error.hpp"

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

void MeshWall::setVertices(const std::vector<Vec3>& x) {
    if (x.size() != mesh_.nVertices())
        throw RunError("wall '" + name() + "': " + std::to_string(x.size()) +
                       " vertex positions for a mesh of " + std::to_string(mesh_.nVertices()));
    std::vector<Triangle> soup(mesh_.nTriangles());
    for (std::size_t t = 0; t < soup.size(); ++t)
        for (int k = 0; k < 3; ++k)
            soup[t][k] =
                x[static_cast<std::size_t>(mesh_.triangle(t)[static_cast<std::size_t>(k)])];
    TriangleMesh moved(soup);
    if (moved.nVertices() != mesh_.nVertices())
        throw RunError("wall '" + name() +
                       "': moving its vertices welded some together (a worn surface folded onto "
                       "itself); use a smaller wear acceleration or update interval");
    mesh_ = std::move(moved);
    reach_ = 0.0;
    for (std::size_t v = 0; v < mesh_.nVertices(); ++v)
        reach_ = std::max(reach_, (mesh_.vertex(v) - motion_.origin).norm());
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
    return touches(p, i, referenceCentre(p, i), out, margin, nullptr, 0);
}

int MeshWall::touchesAmong(const ParticleStore& p, std::size_t i, const NearElement* first,
                           std::size_t n, const Vec3& seenAt, WallTouch* out) const {
    if (n == 0) return 0;
    // By the triangle inequality a triangle within r of the centre now was within r + moved of
    // it at the search; the slack covers the round-off of the distances, and the exact search
    // below decides among what is left.
    const Vec3 c = referenceCentre(p, i);
    const double reach = (p.radius[i] + (c - seenAt).norm()) * (1.0 + 1e-7);
    thread_local std::vector<std::int32_t> near;
    near.clear();
    for (std::size_t k = 0; k < n; ++k)
        if (first[k].distance < reach) near.push_back(first[k].element);
    if (near.empty()) return 0;
    return touches(p, i, c, out, 0.0, near.data(), near.size());
}

int MeshWall::candidateElements(const ParticleStore& p, std::size_t i, double margin,
                                std::vector<NearElement>& list, Vec3& seenAt) const {
    // the triangles within reach, and from them whether any touch is within the margin: the
    // same test as touchesOf with this margin, which looks at no other triangle
    thread_local std::vector<std::int32_t> near;
    const Vec3 c = referenceCentre(p, i);
    const double reach = p.radius[i] + margin;
    mesh_.trianglesNear(c, reach, near);
    if (near.empty()) return 0;
    MeshPoint q[kMaxTouches];
    const int n = mesh_.nearestPointsAmong(c, reach, near.data(), near.size(), q, kMaxTouches);
    bool any = false;
    for (int k = 0; k < n; ++k)
        any = any || p.radius[i] - q[k].distance > -margin;
    if (!any) return 0;
    for (const std::int32_t t : near) {
        const double d = mesh_.distanceTo(t, c);
        float f = static_cast<float>(d);
        if (static_cast<double>(f) > d) f = std::nextafter(f, 0.0f);
        list.push_back({t, f});
    }
    seenAt = c;
    return 1;
}

int MeshWall::touches(const ParticleStore& p, std::size_t i, const Vec3& c, WallTouch* out,
                      double margin, const std::int32_t* among, std::size_t nAmong) const {
    const double r = p.radius[i];
    if (!p.isSphere(i) && !(margin > 0.0)) {
        // the true shape (a candidate search judges it by its bounding sphere, below)
        ContactBody body;
        body.x = c;
        body.rotation = rotation_.transpose() * p.q[i].toRotationMatrix();
        body.shape = &p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
        body.radius = r;
        MeshShapeTouch touch[kMaxTouches];
        int n = shapeMeshContacts(mesh_, body, touch, kMaxTouches, among, nAmong);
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
    const int n = among ? mesh_.nearestPointsAmong(c, r + margin, among, nAmong, near, kMaxTouches)
                        : mesh_.nearestPoints(c, r + margin, near, kMaxTouches);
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

std::vector<Vec3> MeshWall::placedVertices() const {
    std::vector<Vec3> out(mesh_.nVertices());
    for (std::size_t v = 0; v < out.size(); ++v)
        out[v] = placed(mesh_.vertex(v));
    return out;
}

std::vector<Triangle> MeshWall::placedTriangles() const {
    std::vector<Triangle> out = mesh_.soup();
    for (Triangle& t : out)
        for (Vec3& v : t)
            v = placed(v);
    return out;
}

} // namespace dem
