// ctest-label: unit
// Rotation of asymmetric rigid bodies (particles/RigidRotation.hpp): a free body keeps its
// angular momentum and kinetic energy, spin about the intermediate axis is unstable and about
// the other two stable (Euler's equations), and a constant torque spins a body up as theory
// says. The isotropic case reduces to the sphere update.
#include "core/Rotation.hpp"
#include "particles/RigidRotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

double kinetic(const Quat& q, const Vec3& omega, const Vec3& I) {
    const Vec3 wb = q.conjugate() * omega;
    return 0.5 * wb.dot(I.cwiseProduct(wb));
}

/// body-frame angular velocity after t seconds of free motion from body-frame w0
Vec3 freeSpin(const Vec3& I, const Vec3& w0Body, double dt, int steps, Quat* qOut = nullptr,
              double* maxOffAxis = nullptr, int axis = 0) {
    Quat q = Quat::Identity();
    Vec3 omega = w0Body;
    for (int k = 0; k < steps; ++k) {
        rotateRigidBody(q, omega, I, Vec3::Zero(), dt);
        if (maxOffAxis) {
            const Vec3 wb = q.conjugate() * omega;
            *maxOffAxis =
                std::max(*maxOffAxis, std::acos(std::min(1.0, std::abs(wb[axis]) / wb.norm())));
        }
    }
    if (qOut) *qOut = q;
    return q.conjugate() * omega;
}

} // namespace

TEST(RigidRotation, FreeAsymmetricBodyKeepsMomentumAndEnergy) {
    // a blocky grain: I ~ m (b^2 + c^2)/5 with 2:1.5:1 half axes, spinning at 300 rad/s about an
    // oblique axis; dt such that |omega| dt = 1e-3, as in a DEM step
    const Vec3 I(1.3e-10, 2.0e-10, 2.6e-10);
    const Vec3 w0 = Vec3(180.0, -150.0, 190.0);
    const double dt = 1e-3 / w0.norm();
    Quat q = Quat::Identity();
    Vec3 omega = w0;
    const Vec3 L0 = angularMomentum(q, omega, I);
    const double E0 = kinetic(q, omega, I);
    double maxDE = 0.0;
    for (int k = 0; k < 100000; ++k) {
        rotateRigidBody(q, omega, I, Vec3::Zero(), dt);
        if (k % 100 == 0) maxDE = std::max(maxDE, std::abs(kinetic(q, omega, I) - E0) / E0);
    }
    const Vec3 L = angularMomentum(q, omega, I);
    EXPECT_LT((L - L0).norm() / L0.norm(), 1e-10);
    EXPECT_LT(std::abs(kinetic(q, omega, I) - E0) / E0, 1e-6);
    EXPECT_LT(maxDE, 1e-6);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
}

TEST(RigidRotation, IntermediateAxisIsUnstableTheOthersStable) {
    const Vec3 I(1.0, 2.0, 3.0);
    const double eps = 1e-3, dt = 1e-3;
    const int steps = 40000; // 40 s at 1 rad/s: many flips for the intermediate axis
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 w0 = Vec3::Constant(eps);
        w0[axis] = 1.0;
        double off = 0.0;
        freeSpin(I, w0, dt, steps, nullptr, &off, axis);
        if (axis == 1)
            EXPECT_GT(off, 1.0) << "spin about the intermediate axis must tumble";
        else
            EXPECT_LT(off, 0.01) << "spin about axis " << axis << " must stay near it";
    }
}

TEST(RigidRotation, ConstantTorqueSpinsUpAsTheoryPredicts) {
    // torque along a principal axis of an asymmetric body: omega = T t / I, angle = T t^2 / 2I
    const Vec3 I(2e-9, 3e-9, 5e-9);
    const double T = 4e-7, dt = 1e-5;
    const int steps = 20000;
    for (int axis = 0; axis < 3; ++axis) {
        Quat q = Quat::Identity();
        Vec3 omega = Vec3::Zero();
        Vec3 torque = Vec3::Zero();
        torque[axis] = T;
        for (int k = 0; k < steps; ++k)
            rotateRigidBody(q, omega, I, torque, dt);
        const double t = steps * dt;
        EXPECT_NEAR(omega[axis], T * t / I[axis], 1e-9 * T * t / I[axis]);
        const double angle = T * t * t / (2 * I[axis]);
        Vec3 e = Vec3::Zero();
        e[axis] = 1.0;
        const Quat exact(Eigen::AngleAxisd(angle, e));
        EXPECT_NEAR(std::abs(q.dot(exact)), 1.0, 1e-12) << "axis " << axis;
    }
}

TEST(RigidRotation, IsotropicBodyTurnsLikeASphere) {
    const Vec3 I = Vec3::Constant(4e-10);
    const Vec3 omega(50.0, -20.0, 35.0);
    Quat q = Quat(0.3, -0.5, 0.7, 0.1).normalized();
    Vec3 w = omega;
    const Quat sphere = rotatedBy(q, omega, 1e-5);
    rotateRigidBody(q, w, I, Vec3::Zero(), 1e-5);
    EXPECT_NEAR(std::abs(q.dot(sphere)), 1.0, 1e-15);
    EXPECT_NEAR((w - omega).norm(), 0.0, 1e-12 * omega.norm());
}
