// ctest-label: unit
// The orientation update agrees with the exact rotation by omega dt (axis-angle) to round-off,
// on the series branch (small angles) and the trigonometric one, and keeps |q| = 1.
#include "core/Rotation.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace dem;

TEST(Rotation, MatchesExactAxisAngleRotation) {
    std::mt19937_64 rng(4);
    std::normal_distribution<double> nd(0, 1);
    for (const double angle : {1e-9, 1e-6, 1e-4, 5e-3, 0.0199, 0.0201, 0.3, 2.0}) {
        for (int k = 0; k < 50; ++k) {
            const Vec3 axis = Vec3(nd(rng), nd(rng), nd(rng)).normalized();
            const Quat q0 = Quat(nd(rng), nd(rng), nd(rng), nd(rng)).normalized();
            const double dt = 1e-5;
            const Vec3 omega = axis * (angle / dt);
            const Quat exact = (Quat(Eigen::AngleAxisd(angle, axis)) * q0).normalized();
            const Quat got = rotatedBy(q0, omega, dt);
            // q and -q are the same rotation; both codes keep the sign here
            EXPECT_NEAR((got.coeffs() - exact.coeffs()).norm(), 0.0, 4e-16) << "angle " << angle;
            EXPECT_NEAR(got.norm(), 1.0, 4e-16);
        }
    }
}

TEST(Rotation, NormStaysAtOneOverManySteps) {
    Quat q = Quat::Identity();
    const Vec3 omega(120.0, -40.0, 75.0); // rad/s
    for (int k = 0; k < 1000000; ++k)
        q = rotatedBy(q, omega, 1e-6);
    EXPECT_NEAR(q.norm(), 1.0, 1e-13);
    // one million steps of 1 us: the exact rotation by omega * 1 s
    const Quat exact(Eigen::AngleAxisd(omega.norm() * 1.0, omega.normalized()));
    EXPECT_NEAR(std::abs(q.dot(exact)), 1.0, 1e-9);
}
