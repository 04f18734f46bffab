// Rigid motion of a wall: where its reference geometry is at time t, and how fast its surface
// moves there. A turn about a fixed axis, a displacement (sinusoidal vibration per axis, steady
// translation), or both; the wall's velocity enters every contact's relative velocity.
//
//   x(t) = origin + d(t) + R(t) (x_ref - origin),   R(t) = rotation by omega t about axis
//   d(t) = sum_k A_k sin(2 pi f s + phi_k) e_k + v_T s,   s = max(t - start, 0)
//
// Linear vibration along a throw angle theta (x-z plane): A = A0 (cos theta, 0, sin theta), phi =
// 0; circular: equal amplitudes on two axes a quarter period apart; elliptical: unequal ones.
#pragma once

#include "core/Types.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dem {

struct Motion {
    enum class Kind { Static, Rotation, Vibration, Translation };
    Kind kind = Kind::Static;
    Vec3 origin = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();     ///< unit
    double omega = 0.0;            ///< rad/s, right-handed about axis
    Vec3 amplitude = Vec3::Zero(); ///< vibration amplitude per world axis, m
    Vec3 phase = Vec3::Zero();     ///< vibration phase per world axis, rad
    double frequency = 0.0;        ///< vibration frequency, Hz
    Vec3 velocity = Vec3::Zero();  ///< steady translation, m/s
    double start = 0.0;            ///< the displacement begins at this time (a gate opening)

    bool rotates() const { return omega != 0.0; }
    bool displaces() const {
        return (frequency != 0.0 && amplitude.squaredNorm() > 0.0) || velocity.squaredNorm() > 0.0;
    }
    bool moves() const { return rotates() || displaces(); }

    /// displacement of the reference geometry at time t
    Vec3 displacementAt(double t) const {
        t = std::max(t - start, 0.0);
        Vec3 d = velocity * t;
        if (frequency != 0.0)
            for (int k = 0; k < 3; ++k)
                d[k] += amplitude[k] * std::sin(2.0 * kPi * frequency * t + phase[k]);
        return d;
    }
    Vec3 displacementRateAt(double t) const {
        if (t < start) return Vec3::Zero();
        t -= start;
        Vec3 v = velocity;
        if (frequency != 0.0) {
            const double w = 2.0 * kPi * frequency;
            for (int k = 0; k < 3; ++k)
                v[k] += amplitude[k] * w * std::cos(w * t + phase[k]);
        }
        return v;
    }
    /// rotation of the reference geometry at time t
    Eigen::Matrix3d rotationAt(double t) const {
        if (!rotates()) return Eigen::Matrix3d::Identity();
        return Eigen::AngleAxisd(omega * t, axis).toRotationMatrix();
    }
    /// where the rotation axis passes at time t (the point torques are taken about)
    Vec3 centreAt(double t) const { return origin + displacementAt(t); }
    /// maps a reference point to its position at time t
    Vec3 placeAt(const Vec3& ref, double t) const {
        return centreAt(t) + rotationAt(t) * (ref - origin);
    }
    /// maps a world point at time t back to the reference geometry
    Vec3 toReference(const Vec3& x, double t) const {
        return origin + rotationAt(t).transpose() * (x - centreAt(t));
    }
    Vec3 angularVelocity() const { return rotates() ? Vec3(omega * axis) : Vec3::Zero(); }
    /// surface velocity at world point p and time t
    Vec3 velocityAt(const Vec3& p, double t) const {
        return displacementRateAt(t) + angularVelocity().cross(p - centreAt(t));
    }
};

} // namespace dem
