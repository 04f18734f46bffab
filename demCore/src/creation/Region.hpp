// Regions particles are created in (fills, inlets) or removed from (outlets). Each kind is one
// file under creation/regions/, chosen by its 'type' key through regionTable(): a new kind is
// one new file plus one row in Region.cpp.
#pragma once

#include "core/Types.hpp"

#include <memory>
#include <optional>
#include <random>
#include <vector>

namespace dem {

class Dict;

/// What a kind of region knows: whether a sphere fits inside, and its volume.
class RegionShape {
  public:
    virtual ~RegionShape() = default;
    /// a sphere of radius r at x lies entirely inside
    virtual bool fits(const Vec3& x, double r) const = 0;
    virtual double volume() const = 0;
};

class Region {
  public:
    /// shape, with the box [lo, hi] that bounds it
    Region(std::shared_ptr<const RegionShape> shape, const Vec3& lo, const Vec3& hi)
        : shape_(std::move(shape)), lo_(lo), hi_(hi) {}
    /// Reads {type: <a name of the table>, ...}.
    static Region read(const Dict& d);
    /// the axis-aligned box [lo, hi] (regions/BoxRegion.cpp)
    static Region box(const Vec3& lo, const Vec3& hi);
    /// a point where a sphere of radius r fits entirely inside (drawn in the bounding box until
    /// one fits); none after 10,000 draws: the region is too small or too thin for it
    std::optional<Vec3> randomPoint(double r, std::mt19937_64& rng) const;
    double volume() const { return shape_->volume(); }
    bool fits(const Vec3& x, double r) const { return shape_->fits(x, r); }
    Vec3 lo() const { return lo_; }
    Vec3 hi() const { return hi_; }

  private:
    std::shared_ptr<const RegionShape> shape_;
    Vec3 lo_, hi_; ///< bounding box
};

/// A kind's reader: its block (keys beside 'type'), checked.
using RegionReader = Region (*)(const Dict& d);

struct RegionType {
    const char* name;
    RegionReader read;
};

/// The registry, in the order the error messages list it.
const std::vector<RegionType>& regionTable();

} // namespace dem
