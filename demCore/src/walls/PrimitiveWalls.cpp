#include "walls/PrimitiveWalls.hpp"

#include "walls/FlatTouchBatch.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace dem {

PlaneWall::PlaneWall(std::string name, int material, Motion m, Vec3 point, Vec3 normal)
    : Wall(std::move(name), material, m), p0_(point), n0_(normal.normalized()), p_(point), n_(n0_) {
    if (!(normal.norm() > 0.0)) throw CaseError("plane wall '" + name_ + "': zero normal");
}

void PlaneWall::moved(double t) {
    p_ = motion_.placeAt(p0_, t);
    n_ = motion_.rotationAt(t) * n0_;
}

bool PlaneWall::shapeMoves() const {
    // a turn about an axis along the normal maps the plane onto itself, so does a displacement
    // within it
    if (motion_.displaces()) return true;
    if (!motion_.rotates()) return false;
    return motion_.axis.cross(n0_).norm() > 1e-12;
}

namespace {

/// Whether particle i can reach the flat face through o with normal n (into the particle)
/// within margin. Centres behind the face by more than their radius are not touching (they
/// passed through it, or are on the other side of a box).
bool faceInReach(const ParticleStore& p, std::size_t i, const Vec3& o, const Vec3& n,
                 double margin) {
    const double dc = (p.x[i] - o).dot(n);
    if (dc > p.radius[i] + margin || dc < -p.radius[i] - margin) return false;
    if (!p.isSphere(i) && margin == 0.0) {
        // a shape that its bounding box keeps off the face needs no support point (most of a
        // bed's candidates): the box reaches no deeper along -n than the shape itself
        const Superquadric& s = p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
        if (dc >= boxSupport(s, p.q[i].conjugate() * n)) return false;
    }
    return true;
}

} // namespace

int PlaneWall::flatFacesOf(const ParticleStore& p, std::size_t i, FlatFace* out,
                           double margin) const {
    if (!faceInReach(p, i, p_, n_, margin)) return 0;
    out[0] = {p_, n_, 0};
    return 1;
}

int PlaneWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                         double margin) const {
    FlatFace faces[kMaxTouches];
    return flatTouches(p, i, faces, flatFacesOf(p, i, faces, margin), out, margin);
}

BoxWall::BoxWall(std::string name, int material, Vec3 lo, Vec3 hi)
    : Wall(std::move(name), material, Motion{}), lo_(lo), hi_(hi) {
    if (!((hi - lo).minCoeff() > 0.0))
        throw CaseError("box wall '" + name_ + "': max must exceed min in every direction");
}

int BoxWall::flatFacesOf(const ParticleStore& p, std::size_t i, FlatFace* out,
                         double margin) const {
    // at most one face per axis, the nearer: a particle smaller than the box touches three
    // faces at a corner
    int n = 0;
    for (int a = 0; a < 3; ++a) {
        const bool low = p.x[i][a] - lo_[a] <= hi_[a] - p.x[i][a];
        Vec3 normal = Vec3::Zero();
        normal[a] = low ? 1.0 : -1.0;
        const Vec3& o = low ? lo_ : hi_;
        if (faceInReach(p, i, o, normal, margin)) out[n++] = {o, normal, 2 * a + (low ? 0 : 1)};
    }
    return n;
}

int BoxWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out, double margin) const {
    FlatFace faces[kMaxTouches];
    return flatTouches(p, i, faces, flatFacesOf(p, i, faces, margin), out, margin);
}

CylinderWall::CylinderWall(std::string name, int material, Motion m, Vec3 base, Vec3 axis,
                           double radius, double length, bool capped)
    : Wall(std::move(name), material, m), base_(base), axis_(axis.normalized()), radius_(radius),
      length_(length), capped_(capped) {
    if (!(radius > 0.0)) throw CaseError("cylinder wall '" + name_ + "': radius must be > 0");
}

int CylinderWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                            double margin) const {
    // the part of a point's offset from the axis that is perpendicular to it
    auto radialOf = [&](const Vec3& x) {
        const Vec3 rel = x - base_;
        return Vec3(rel - rel.dot(axis_) * axis_);
    };
    const double r = p.radius[i];
    const double s = (p.x[i] - base_).dot(axis_);
    const Vec3 radial = radialOf(p.x[i]);
    const double d = radial.norm();
    int n = 0;
    if (d + r > radius_ - margin && d > 0.0) {
        // the point farthest from the axis: for a sphere (and a bounding sphere) along its
        // centre's radial direction; for other shapes the support point, re-aimed twice along
        // its own radial direction
        Vec3 outward = radial / d;
        Vec3 deep = deepestPoint(p, i, -outward, margin);
        const bool trueShape = !p.isSphere(i) && !(margin > 0.0);
        for (int k = 0; k < 2 && trueShape; ++k) {
            const Vec3 dr = radialOf(deep);
            if (dr.norm() > 0.0) outward = dr / dr.norm();
            deep = deepestPoint(p, i, -outward);
        }
        const double overlap = radialOf(deep).norm() - radius_;
        if (overlap > -margin) {
            // concave shell: the effective radius of curvature is 1 / (1/r - 1/R)
            const double rc = p.equivalentRadius(i);
            const double effR = rc < radius_ ? rc * radius_ / (radius_ - rc) : rc;
            out[n++] = {static_cast<std::uint32_t>(i), 0, Vec3(-outward), overlap, effR,
                        deep - 0.5 * overlap * outward};
        }
    }
    if (capped_) {
        const bool low = s <= length_ - s;
        const FlatFace cap{low ? base_ : Vec3(base_ + length_ * axis_), low ? axis_ : Vec3(-axis_),
                           low ? 1 : 2};
        if (faceInReach(p, i, cap.origin, cap.normal, margin))
            n += flatTouches(p, i, &cap, 1, out + n, margin);
    }
    return n;
}

} // namespace dem
