// The cells an analysis samples particles in (mixing indices, sampled fields): a Cartesian grid
// over a box, or a cylindrical one about an axis (a drum's or a mill's frame: rings x sectors x
// slices). cellOf() gives a point's cell, or -1 outside the grid.
//   cells: {type: box, min: [..], max: [..], divisions: [nx, ny, nz]}
//   cells: {type: cylinder, origin: [..], axis: [..], radius: R, length: L,
//           divisions: [nr, ntheta, naxial]}      (rings of equal width, from origin along axis)
#pragma once

#include "core/Types.hpp"

#include <array>
#include <string>

namespace dem {

class Dict;

class SamplingGrid {
  public:
    static SamplingGrid read(const Dict& d);
    static SamplingGrid box(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& n);
    static SamplingGrid cylinder(const Vec3& origin, const Vec3& axis, double radius, double length,
                                 const std::array<int, 3>& n);

    int cellCount() const { return n_[0] * n_[1] * n_[2]; }
    int cellOf(const Vec3& x) const;
    /// the cell's (i, j, k): x, y, z for a box; ring, sector, slice for a cylinder
    std::array<int, 3> divisions() const { return n_; }
    bool cylindrical() const { return cylindrical_; }
    /// volume of cell c, m^3
    double cellVolume(int c) const;

  private:
    bool cylindrical_ = false;
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Ones(); // box
    Vec3 origin_ = Vec3::Zero(), axis_ = Vec3::UnitZ(), e1_ = Vec3::UnitX(), e2_ = Vec3::UnitY();
    double radius_ = 1.0, length_ = 1.0; // cylinder
    std::array<int, 3> n_ = {1, 1, 1};
};

} // namespace dem
