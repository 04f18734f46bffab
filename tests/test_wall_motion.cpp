// ctest-label: unit
// Wall motions: vibration, translation with a start time, and prescribed tables interpolate and
// differentiate as they should; a table that turns at a constant rate is the steady rotation;
// a sphere on a floor lifted by a table rides up with it.
#include "TestSupport.hpp"
#include "motions/RotationMotion.hpp"
#include "motions/TableMotion.hpp"
#include "motions/TranslationMotion.hpp"
#include "motions/VibrationMotion.hpp"
#include "walls/Motion.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace dem;

TEST(WallMotion, VibrationAndGatedTranslation) {
    // elliptical in x-z
    const Motion v = vibrationMotion(Vec3::Zero(), Vec3(0.002, 0.0, 0.001),
                                     Vec3(0.0, 0.0, 0.5 * kPi), 20.0);
    const double w = 2 * kPi * 20.0;
    for (const double t : {0.004, 0.013, 0.031}) {
        EXPECT_NEAR(v.displacementAt(t).x(), 0.002 * std::sin(w * t), 1e-15);
        EXPECT_NEAR(v.displacementAt(t).z(), 0.001 * std::cos(w * t), 1e-15);
        EXPECT_NEAR(v.displacementRateAt(t).x(), 0.002 * w * std::cos(w * t), 1e-12);
        // the surface velocity is the rate of the placement, by central differences
        const Vec3 ref(0.3, 0.1, 0.0);
        const double h = 1e-7;
        const Vec3 fd = (v.placeAt(ref, t + h) - v.placeAt(ref, t - h)) / (2 * h);
        EXPECT_LT((fd - v.velocityAt(v.placeAt(ref, t), t)).norm(), 1e-8);
    }
    const Motion gate = translationMotion(Vec3::Zero(), Vec3(0, 0, -5), 0.4);
    EXPECT_EQ(gate.displacementAt(0.3), Vec3::Zero());
    EXPECT_EQ(gate.displacementRateAt(0.3), Vec3::Zero());
    EXPECT_NEAR(gate.displacementAt(0.5).z(), -0.5, 1e-12);
}

TEST(WallMotion, TablesInterpolateAndHoldTheirEnds) {
    auto table = std::make_shared<MotionRows>();
    table->time = {0.0, 1.0, 2.0};
    table->d = {Vec3::Zero(), Vec3(0.1, 0.0, 0.2), Vec3(0.1, 0.0, 0.2)};
    table->angle = {0.0, 0.5 * kPi, 0.5 * kPi};
    const Motion m = tableMotion(Vec3::Zero(), Vec3::UnitZ(), table);
    EXPECT_TRUE(m.rotates());
    EXPECT_TRUE(m.displaces());
    EXPECT_LT((m.displacementAt(0.5) - Vec3(0.05, 0, 0.1)).norm(), 1e-15);
    EXPECT_LT((m.displacementRateAt(0.5) - Vec3(0.1, 0, 0.2)).norm(), 1e-15);
    EXPECT_NEAR(m.angleAt(0.5), 0.25 * kPi, 1e-15);
    EXPECT_NEAR(m.angularSpeedAt(0.5), 0.5 * kPi, 1e-15);
    EXPECT_EQ(m.displacementRateAt(1.5), Vec3::Zero());
    EXPECT_EQ(m.angularSpeedAt(1.5), 0.0);
    EXPECT_LT((m.displacementAt(7.0) - Vec3(0.1, 0, 0.2)).norm(), 1e-15) << "held after the end";
    EXPECT_EQ(m.displacementRateAt(7.0), Vec3::Zero());

    // a table turning at a constant rate is the steady rotation
    const Motion steady = rotationMotion(Vec3(0.1, 0, 0), Vec3(1, 2, 2), 2.0);
    auto turn = std::make_shared<MotionRows>();
    turn->time = {0.0, 10.0};
    turn->d = {Vec3::Zero(), Vec3::Zero()};
    turn->angle = {0.0, 20.0};
    const Motion tab = tableMotion(Vec3(0.1, 0, 0), Vec3(1, 2, 2), turn);
    for (const double t : {0.1, 1.7, 4.2}) {
        const Vec3 x(0.3, -0.2, 0.5);
        EXPECT_LT((tab.placeAt(x, t) - steady.placeAt(x, t)).norm(), 1e-12);
        EXPECT_LT((tab.velocityAt(x, t) - steady.velocityAt(x, t)).norm(), 1e-12);
    }
}

TEST(WallMotion, SphereRidesAFloorLiftedByATable) {
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 1e4, 0.3, 0.5);
    auto lift = std::make_shared<MotionRows>();
    lift->time = {0.0, 0.1, 0.3};
    lift->d = {Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 0.004)}; // rest, then up 4 mm at 2 cm/s
    const Motion m = tableMotion(Vec3::Zero(), Vec3::UnitZ(), lift);
    s->walls.push_back(std::make_unique<PlaneWall>("floor", 1, m, Vec3::Zero(), Vec3::UnitZ()));
    const double r = 0.003;
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(0, 0, r));
    const double overlap = s->particles.mass[0] * 9.81 / 1e4;
    s->particles.x[0].z() = r - overlap;
    s->dt = s->minCollisionTime(1.0) / 40.0;
    s->skin = 0.0005;
    s->initialise();
    while (s->time() < 0.35) {
        s->step();
        if (s->time() > 0.12 && s->time() < 0.28) { // lifting at 2 cm/s: the sphere goes along
            ASSERT_NEAR(s->particles.v[0].z(), 0.02, 0.002) << "t " << s->time();
        }
    }
    EXPECT_NEAR(s->particles.x[0].z(), 0.004 + r - overlap, 1e-3 * r);
}
