// 'translation': steady displacement at velocity v from time `start` on, d(t) = v max(t - start,
// 0) (a gate opening, a blade pushing a pile). In the case file: velocity, start.
#pragma once

#include "walls/Motion.hpp"

namespace dem {

class Translation final : public MotionLaw {
  public:
    Translation(const Vec3& velocity, double start) : velocity_(velocity), start_(start) {}
    Vec3 displacement(double t) const override;
    Vec3 displacementRate(double t) const override;
    bool displaces() const override { return velocity_.squaredNorm() > 0.0; }

  private:
    Vec3 velocity_; ///< m/s
    double start_;  ///< s
};

/// A wall (reference point origin) moving at velocity from time start on.
Motion translationMotion(const Vec3& origin, const Vec3& velocity, double start = 0.0);

} // namespace dem
