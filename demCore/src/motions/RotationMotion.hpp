// 'rotation': a steady turn at omega about a fixed axis, a(t) = omega t (drums, mills, mixers).
// In the case file: rpm, or criticalSpeedFraction for a drum (of the speed at which a particle
// of mean size touching the shell centrifuges, sqrt(g / (R - r))); origin and axis default to
// the wall's own.
#pragma once

#include "walls/Motion.hpp"

namespace dem {

class SteadyRotation final : public MotionLaw {
  public:
    explicit SteadyRotation(double omega) : omega_(omega) {}
    double angle(double t) const override { return omega_ * t; }
    double angularSpeed(double /*t*/) const override { return omega_; }
    bool rotates() const override { return omega_ != 0.0; }
    double omega() const { return omega_; }

  private:
    double omega_; ///< rad/s
};

/// A wall turning at omega (rad/s) about the axis through origin.
Motion rotationMotion(const Vec3& origin, const Vec3& axis, double omega);

} // namespace dem
