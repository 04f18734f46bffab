#include "walls/Wall.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace dem {

PlaneWall::PlaneWall(std::string name, int material, Motion m, Vec3 point, Vec3 normal)
    : Wall(std::move(name), material, m), p0_(point), n0_(normal.normalized()), p_(point), n_(n0_) {
    if (!(normal.norm() > 0.0)) throw CaseError("plane wall '" + name_ + "': zero normal");
}

void PlaneWall::setTime(double t) {
    p_ = motion_.placeAt(p0_, t);
    n_ = motion_.rotationAt(t) * n0_;
}

bool PlaneWall::shapeMoves() const {
    // a turn about an axis along the normal maps the plane onto itself
    if (motion_.kind == Motion::Kind::Static || motion_.omega == 0.0) return false;
    return motion_.axis.cross(n0_).norm() > 1e-12;
}

int PlaneWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                         double margin) const {
    const double d = (p.x[i] - p_).dot(n_);
    const double overlap = p.radius[i] - d;
    if (!(overlap > -margin && d > -p.radius[i] - margin)) return 0; // behind by more than r
    out[0] = {static_cast<std::uint32_t>(i), 0, n_, overlap, p.radius[i]};
    return 1;
}

BoxWall::BoxWall(std::string name, int material, Vec3 lo, Vec3 hi)
    : Wall(std::move(name), material, Motion{}), lo_(lo), hi_(hi) {
    if (!((hi - lo).minCoeff() > 0.0))
        throw CaseError("box wall '" + name_ + "': max must exceed min in every direction");
}

int BoxWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out, double margin) const {
    // at most one face per axis: a particle smaller than the box touches three faces at a corner
    const double r = p.radius[i] + margin;
    int n = 0;
    for (int a = 0; a < 3; ++a) {
        const double dLo = p.x[i][a] - lo_[a];
        const double dHi = hi_[a] - p.x[i][a];
        Vec3 normal = Vec3::Zero();
        if (dLo < r && dLo <= dHi) {
            normal[a] = 1.0;
            out[n++] = {static_cast<std::uint32_t>(i), 2 * a, normal, p.radius[i] - dLo,
                        p.radius[i]};
        } else if (dHi < r) {
            normal[a] = -1.0;
            out[n++] = {static_cast<std::uint32_t>(i), 2 * a + 1, normal, p.radius[i] - dHi,
                        p.radius[i]};
        }
    }
    return n;
}

CylinderWall::CylinderWall(std::string name, int material, Motion m, Vec3 base, Vec3 axis,
                           double radius, double length, bool capped)
    : Wall(std::move(name), material, m), base_(base), axis_(axis.normalized()), radius_(radius),
      length_(length), capped_(capped) {
    if (!(radius > 0.0)) throw CaseError("cylinder wall '" + name_ + "': radius must be > 0");
}

int CylinderWall::touchesOf(const ParticleStore& p, std::size_t i, WallTouch* out,
                            double margin) const {
    const double r = p.radius[i];
    const Vec3 rel = p.x[i] - base_;
    const double s = rel.dot(axis_);
    const Vec3 radial = rel - s * axis_;
    const double d = radial.norm();
    int n = 0;
    if (d + r > radius_ - margin && d > 0.0) {
        // concave shell: the effective radius of curvature is 1 / (1/r - 1/R)
        const double effR = r < radius_ ? r * radius_ / (radius_ - r) : r;
        out[n++] = {static_cast<std::uint32_t>(i), 0, Vec3(-radial / d), d + r - radius_, effR};
    }
    if (capped_) {
        if (s < r + margin && s <= length_ - s)
            out[n++] = {static_cast<std::uint32_t>(i), 1, axis_, r - s, r};
        else if (length_ - s < r + margin)
            out[n++] = {static_cast<std::uint32_t>(i), 2, Vec3(-axis_), r - (length_ - s), r};
    }
    return n;
}

} // namespace dem
