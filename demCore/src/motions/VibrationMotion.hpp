// 'vibration': sinusoidal displacement per world axis, starting at `start` (screens, feeders):
//
//   d(t) = sum_k A_k sin(2 pi f s + phi_k) e_k,   s = max(t - start, 0)
//
// Linear vibration along a throw angle theta (x-z plane): A = A0 (cos theta, 0, sin theta),
// phi = 0; circular: equal amplitudes on two axes a quarter period apart; elliptical: unequal
// ones. In the case file: frequency (Hz), amplitude ([ax, ay, az], or one number along
// 'direction'), phase (degrees, one or per axis), origin, start.
#pragma once

#include "walls/Motion.hpp"

namespace dem {

class Vibration final : public MotionLaw {
  public:
    Vibration(const Vec3& amplitude, const Vec3& phase, double frequency, double start)
        : amplitude_(amplitude), phase_(phase), frequency_(frequency), start_(start) {}
    Vec3 displacement(double t) const override;
    Vec3 displacementRate(double t) const override;
    bool displaces() const override {
        return frequency_ != 0.0 && amplitude_.squaredNorm() > 0.0;
    }

  private:
    Vec3 amplitude_; ///< per world axis, m
    Vec3 phase_;     ///< per world axis, rad
    double frequency_, start_;
};

/// A wall vibrating about origin (amplitude per axis in m, phase per axis in rad, Hz, s).
Motion vibrationMotion(const Vec3& origin, const Vec3& amplitude, const Vec3& phase,
                       double frequency, double start = 0.0);

} // namespace dem
