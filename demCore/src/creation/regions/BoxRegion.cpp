// 'box': the axis-aligned box {min, max}.
#include "creation/Region.hpp"
#include "io/Dict.hpp"

namespace dem {

namespace {
class BoxRegion final : public RegionShape {
  public:
    BoxRegion(const Vec3& lo, const Vec3& hi) : lo_(lo), hi_(hi) {}
    bool fits(const Vec3& x, double r) const override {
        return (x - lo_).minCoeff() >= r && (hi_ - x).minCoeff() >= r;
    }
    double volume() const override { return (hi_ - lo_).prod(); }

  private:
    Vec3 lo_, hi_;
};
} // namespace

Region Region::box(const Vec3& lo, const Vec3& hi) {
    return Region(std::make_shared<BoxRegion>(lo, hi), lo, hi);
}

Region readBoxRegion(const Dict& d) {
    const Vec3 lo = d.getVec3("min"), hi = d.getVec3("max");
    if (!((hi - lo).minCoeff() > 0)) d.fail("max", "max > min in every direction");
    return Region::box(lo, hi);
}

} // namespace dem
