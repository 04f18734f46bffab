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
#include <memory>
#include <vector>

namespace dem {

/// Prescribed motion: rows (time, displacement, angle about the motion's axis).
struct MotionTable {
    std::vector<double> time;  ///< increasing
    std::vector<Vec3> d;       ///< displacement, m
    std::vector<double> angle; ///< rad (empty: no rotation)

    /// Segment k with time[k] <= t < time[k+1] and the fraction along it; clamped at the ends.
    void locate(double t, std::size_t& k, double& f) const {
        if (t <= time.front()) {
            k = 0, f = 0.0;
            return;
        }
        if (t >= time.back()) {
            k = time.size() - 2, f = 1.0;
            return;
        }
        k = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) -
            1;
        f = (t - time[k]) / (time[k + 1] - time[k]);
    }
    bool inside(double t) const { return t > time.front() && t < time.back(); }
};

struct Motion {
    enum class Kind { Static, Rotation, Vibration, Translation, Table };
    Kind kind = Kind::Static;
    Vec3 origin = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();     ///< unit
    double omega = 0.0;            ///< rad/s, right-handed about axis
    Vec3 amplitude = Vec3::Zero(); ///< vibration amplitude per world axis, m
    Vec3 phase = Vec3::Zero();     ///< vibration phase per world axis, rad
    double frequency = 0.0;        ///< vibration frequency, Hz
    Vec3 velocity = Vec3::Zero();  ///< steady translation, m/s
    double start = 0.0;            ///< the displacement begins at this time (a gate opening)
    std::shared_ptr<const MotionTable> table; ///< prescribed (Kind::Table)

    bool rotates() const { return omega != 0.0 || (table && !table->angle.empty()); }
    bool displaces() const {
        return table || (frequency != 0.0 && amplitude.squaredNorm() > 0.0) ||
               velocity.squaredNorm() > 0.0;
    }
    bool moves() const { return rotates() || displaces(); }

    /// displacement of the reference geometry at time t
    Vec3 displacementAt(double t) const {
        if (table) {
            std::size_t k;
            double f;
            table->locate(t, k, f);
            return table->d[k] + f * (table->d[k + 1] - table->d[k]);
        }
        t = std::max(t - start, 0.0);
        Vec3 d = velocity * t;
        if (frequency != 0.0)
            for (int k = 0; k < 3; ++k)
                d[k] += amplitude[k] * std::sin(2.0 * kPi * frequency * t + phase[k]);
        return d;
    }
    Vec3 displacementRateAt(double t) const {
        if (table) {
            if (!table->inside(t)) return Vec3::Zero();
            std::size_t k;
            double f;
            table->locate(t, k, f);
            return (table->d[k + 1] - table->d[k]) / (table->time[k + 1] - table->time[k]);
        }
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
    /// angle turned about the axis by time t, rad
    double angleAt(double t) const {
        if (table) {
            if (table->angle.empty()) return 0.0;
            std::size_t k;
            double f;
            table->locate(t, k, f);
            return table->angle[k] + f * (table->angle[k + 1] - table->angle[k]);
        }
        return omega * t;
    }
    /// angular speed about the axis at time t, rad/s
    double angularSpeedAt(double t) const {
        if (!table) return omega;
        if (table->angle.empty() || !table->inside(t)) return 0.0;
        std::size_t k;
        double f;
        table->locate(t, k, f);
        return (table->angle[k + 1] - table->angle[k]) / (table->time[k + 1] - table->time[k]);
    }
    /// rotation of the reference geometry at time t
    Eigen::Matrix3d rotationAt(double t) const {
        if (!rotates()) return Eigen::Matrix3d::Identity();
        return Eigen::AngleAxisd(angleAt(t), axis).toRotationMatrix();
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
    Vec3 angularVelocityAt(double t) const {
        return rotates() ? Vec3(angularSpeedAt(t) * axis) : Vec3::Zero();
    }
    /// The velocity field at time t, rate + omega x (x - centre), as one value: a loop over
    /// many points evaluates the motion once.
    struct Field {
        Vec3 rate, omega, centre;
        Vec3 velocityAt(const Vec3& x) const { return rate + omega.cross(x - centre); }
    };
    Field fieldAt(double t) const {
        return {displacementRateAt(t), angularVelocityAt(t), centreAt(t)};
    }
    /// surface velocity at world point p and time t
    Vec3 velocityAt(const Vec3& p, double t) const { return fieldAt(t).velocityAt(p); }
};

} // namespace dem
