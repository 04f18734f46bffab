// 'cylinder': the solid cylinder from 'base' along 'axis', {radius, length}.
#include "creation/Region.hpp"
#include "io/Dict.hpp"

namespace dem {

namespace {
class CylinderRegion final : public RegionShape {
  public:
    CylinderRegion(const Vec3& base, const Vec3& axis, double radius, double length)
        : base_(base), axis_(axis), radius_(radius), length_(length) {}
    bool fits(const Vec3& x, double r) const override {
        const Vec3 rel = x - base_;
        const double s = rel.dot(axis_);
        return s >= r && s <= length_ - r && (rel - s * axis_).norm() <= radius_ - r;
    }
    double volume() const override { return kPi * radius_ * radius_ * length_; }

  private:
    Vec3 base_, axis_; ///< axis unit
    double radius_, length_;
};
} // namespace

Region readCylinderRegion(const Dict& d) {
    const Vec3 base = d.getVec3("base");
    Vec3 axis = d.getVec3("axis");
    if (!(axis.norm() > 0)) d.fail("axis", "a non-zero direction");
    axis.normalize();
    const double radius = d.getPositive("radius");
    const double length = d.getPositive("length");
    const Vec3 top = base + length * axis;
    const Vec3 lo = base.cwiseMin(top) - Vec3::Constant(radius);
    const Vec3 hi = base.cwiseMax(top) + Vec3::Constant(radius);
    return Region(std::make_shared<CylinderRegion>(base, axis, radius, length), lo, hi);
}

} // namespace dem
