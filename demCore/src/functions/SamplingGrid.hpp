// The cells an analysis samples particles in (mixing indices, sampled fields): a Cartesian grid
// over a box, or a cylindrical one about an axis (a drum's or a mill's frame: rings x sectors x
// slices). cellOf() gives a point's cell, or -1 outside the grid.
//   cells: {type: box, min: [..], max: [..], divisions: [nx, ny, nz]}
//   cells: {type: cylinder, origin: [..], axis: [..], radius: R, length: L,
//           divisions: [nr, ntheta, naxial]}      (rings of equal width, from origin along axis)
#pragma once

#include "core/Types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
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
    /// cell c's centre (a cylinder's: the middle radius, angle and height of its ring sector)
    Vec3 cellCentre(int c) const;
    /// Calls f(c) for every cell whose centre may lie within `radius` of x (a superset: the
    /// caller tests the distance).
    template <class F> void forCellsNear(const Vec3& x, double radius, F&& f) const;

  private:
    /// the range [lo, hi] of cell indices along direction k that centres between u0 and u1
    /// (fractions of the grid's extent) can fall in, clipped to the grid
    void clip(int k, double u0, double u1, int& lo, int& hi) const;

    bool cylindrical_ = false;
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Ones(); // box
    Vec3 origin_ = Vec3::Zero(), axis_ = Vec3::UnitZ(), e1_ = Vec3::UnitX(), e2_ = Vec3::UnitY();
    double radius_ = 1.0, length_ = 1.0; // cylinder
    std::array<int, 3> n_ = {1, 1, 1};
};

template <class F> void SamplingGrid::forCellsNear(const Vec3& x, double radius, F&& f) const {
    int lo[3], hi[3];
    bool allSectors = false;
    if (!cylindrical_) {
        for (int k = 0; k < 3; ++k)
            clip(k, (x[k] - radius - lo_[k]) / (hi_[k] - lo_[k]),
                 (x[k] + radius - lo_[k]) / (hi_[k] - lo_[k]), lo[k], hi[k]);
    } else {
        const Vec3 r = x - origin_;
        const double a = r.dot(axis_), s = r.dot(e1_), t = r.dot(e2_);
        const double rho = std::sqrt(s * s + t * t);
        clip(0, (rho - radius) / radius_, (rho + radius) / radius_, lo[0], hi[0]);
        clip(2, (a - radius) / length_, (a + radius) / length_, lo[2], hi[2]);
        if (rho <= radius) {
            allSectors = true;
        } else {
            const double half = std::asin(std::min(1.0, radius / rho)) / (2.0 * kPi);
            double theta = std::atan2(t, s) / (2.0 * kPi);
            if (theta < 0.0) theta += 1.0;
            lo[1] = static_cast<int>(std::floor((theta - half) * n_[1] - 0.5));
            hi[1] = static_cast<int>(std::ceil((theta + half) * n_[1] - 0.5));
            if (hi[1] - lo[1] + 1 >= n_[1]) allSectors = true;
        }
        if (allSectors) lo[1] = 0, hi[1] = n_[1] - 1;
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j) {
            const int jj = ((j % n_[1]) + n_[1]) % n_[1]; // sectors wrap round
            for (int i = lo[0]; i <= hi[0]; ++i)
                f((k * n_[1] + jj) * n_[0] + i);
        }
}

} // namespace dem
