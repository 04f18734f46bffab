// 'table': a prescribed motion, rows "t dx dy dz [angle in degrees]" read from a file,
// interpolated linearly between rows and held at the first and last row outside them
// (recorded liner motion, a crusher's eccentric, anything a formula does not give).
#pragma once

#include "walls/Motion.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace dem {

/// The rows of a prescribed motion: time, displacement, angle about the motion's axis.
struct MotionRows {
    std::vector<double> time;  ///< increasing
    std::vector<Vec3> d;       ///< displacement, m
    std::vector<double> angle; ///< rad (empty: no rotation)

    /// Segment k with time[k] <= t < time[k+1] and the fraction along it; clamped at the ends.
    void locate(double t, std::size_t& k, double& f) const;
    bool inside(double t) const { return t > time.front() && t < time.back(); }
};

class TableMotion final : public MotionLaw {
  public:
    explicit TableMotion(std::shared_ptr<const MotionRows> rows) : rows_(std::move(rows)) {}
    Vec3 displacement(double t) const override;
    Vec3 displacementRate(double t) const override;
    double angle(double t) const override;
    double angularSpeed(double t) const override;
    bool rotates() const override { return !rows_->angle.empty(); }
    bool displaces() const override { return true; }

  private:
    std::shared_ptr<const MotionRows> rows_;
};

/// Reads a motion file: rows "t dx dy dz [angle in degrees]", '#' comments, times increasing,
/// at least two rows, all rows alike. Throws CaseError naming the file and row.
std::shared_ptr<const MotionRows> readMotionRows(const std::filesystem::path& file);

/// A wall following rows about origin and axis.
Motion tableMotion(const Vec3& origin, const Vec3& axis, std::shared_ptr<const MotionRows> rows);

} // namespace dem
