// Rigid motion of a wall: where its reference geometry is at time t, and how fast its surface
// moves there. What moves it is a MotionLaw - a displacement d(t) of the reference geometry
// and an angle a(t) turned about a fixed axis, with their rates:
//
//   x(t) = origin + d(t) + R(t) (x_ref - origin),   R(t) = rotation by a(t) about axis
//
// Each kind of motion (rotation, vibration, translation, a prescribed table, ...) is one law in
// its own file under motions/, chosen by name from the case file (motions/MotionTable.hpp). No
// law: the wall stands still. The wall's velocity enters every contact's relative velocity.
#pragma once

#include "core/Types.hpp"

#include <Eigen/Geometry>
#include <memory>

namespace dem {

/// What a kind of motion prescribes, as functions of time (s).
class MotionLaw {
  public:
    virtual ~MotionLaw() = default;
    /// displacement of the reference geometry, m, and its rate, m/s
    virtual Vec3 displacement(double /*t*/) const { return Vec3::Zero(); }
    virtual Vec3 displacementRate(double /*t*/) const { return Vec3::Zero(); }
    /// angle turned about the motion's axis, rad, and its rate, rad/s (right-handed)
    virtual double angle(double /*t*/) const { return 0.0; }
    virtual double angularSpeed(double /*t*/) const { return 0.0; }
    /// whether the angle can change, and whether the displacement can (false lets walls skip
    /// work: a plane that never moves needs no candidate search per step)
    virtual bool rotates() const { return false; }
    virtual bool displaces() const { return false; }
};

struct Motion {
    Vec3 origin = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();            ///< unit
    std::shared_ptr<const MotionLaw> law; ///< none: static

    bool rotates() const { return law && law->rotates(); }
    bool displaces() const { return law && law->displaces(); }
    bool moves() const { return rotates() || displaces(); }

    /// displacement of the reference geometry at time t
    Vec3 displacementAt(double t) const { return law ? law->displacement(t) : Vec3::Zero(); }
    Vec3 displacementRateAt(double t) const {
        return law ? law->displacementRate(t) : Vec3::Zero();
    }
    /// angle turned about the axis by time t, rad
    double angleAt(double t) const { return law ? law->angle(t) : 0.0; }
    /// angular speed about the axis at time t, rad/s
    double angularSpeedAt(double t) const { return law ? law->angularSpeed(t) : 0.0; }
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
