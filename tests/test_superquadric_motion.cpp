// ctest-label: unit
// Superquadric particles in the time step: free tumbling keeps energy and angular momentum, a
// blocky grain comes to rest flat on a floor at the overlap its weight gives, and an elastic,
// frictionless grain bouncing on a floor keeps its energy while trading it between translation
// and rotation. Walls find superquadric contacts through the shape's support point. (The bounce
// test caught wall candidates chosen by the true shape: a turning grain then reached the floor
// with a corner between two candidate searches, unseen; candidates now use the bounding sphere.)
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "particles/RigidRotation.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

using namespace dem;

namespace {

const Superquadric kGrain = Superquadric::uniform(0.003, 0.002, 0.0012, 6.0);

/// the grain above a floor, under gravity when asked, with dt = t_c / stepsPerCollision
std::unique_ptr<Simulation> grainOverFloor(double e, double mu, const Quat& q, const Vec3& x0,
                                           double stepsPerCollision = 50, bool gravity = false) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 2e4, e, mu);
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    s->particles.addSuperquadric(0, 0, kGrain, 2500.0, x0, q);
    if (gravity) s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / stepsPerCollision;
    s->skin = 0.0005;
    return s;
}

/// turned by `angle` about `axis`
Quat tilted(double angle, const Vec3& axis) {
    return Quat(Eigen::AngleAxisd(angle, axis.normalized()));
}

} // namespace

TEST(SuperquadricMotion, FreeTumblingKeepsEnergyAndAngularMomentum) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 2e4, 0.5, 0.5);
    s->particles.addSuperquadric(0, 0, kGrain, 2500.0, Vec3::Zero(),
                                 Quat(0.9, 0.1, -0.3, 0.2).normalized(), Vec3(0.1, 0, 0),
                                 Vec3(150, -220, 90));
    s->dt = 1e-3 / s->particles.omega[0].norm();
    s->initialise();
    const ParticleStore& p = s->particles;
    const Vec3 L0 = angularMomentum(p.q[0], p.omega[0], p.principalInertia(0));
    const double E0 = s->energy().total();
    for (int k = 0; k < 100000; ++k)
        s->step();
    const Vec3 L = angularMomentum(p.q[0], p.omega[0], p.principalInertia(0));
    EXPECT_LT((L - L0).norm() / L0.norm(), 1e-10);
    EXPECT_LT(std::abs(s->energy().total() - E0) / E0, 1e-6);
    EXPECT_NEAR(p.x[0].x(), 0.1 * s->time(), 1e-12);
}

TEST(SuperquadricMotion, BlockyGrainSettlesFlatOnTheFloor) {
    // dropped slightly tilted from just above the floor, damped and frictional: it rocks onto
    // its largest face and rests where the spring carries its weight, overlap m g / kn
    auto s = grainOverFloor(0.3, 0.5, tilted(0.15, Vec3(1, 1, 0)), Vec3(0, 0, 0.0025), 25, true);
    s->initialise();
    while (s->time() < 0.6)
        s->step();
    const ParticleStore& p = s->particles;
    const double overlap = p.mass[0] * 9.81 / 2e4;
    EXPECT_NEAR(p.x[0].z(), kGrain.halfAxes.z() - overlap, 2e-3 * overlap)
        << "rest height of the centre";
    // flat: the body z axis points up
    EXPECT_GT((p.q[0] * Vec3::UnitZ()).z(), 1.0 - 1e-6);
    EXPECT_LT(p.v[0].norm(), 1e-4);
    EXPECT_LT(p.omega[0].norm(), 1e-2);
    EXPECT_EQ(s->contactStats().wallContacts, 1u);
}

TEST(SuperquadricMotion, ElasticFrictionlessBouncesKeepTheEnergy) {
    // tilted, so each impact off the centre of mass spins it: energy moves between
    // translation and rotation, and the sum stays
    auto s = grainOverFloor(1.0, 0.0, tilted(0.7, Vec3(0.3, 1, 0.2)), Vec3(0, 0, 0.006), 50, true);
    s->initialise();
    const double E0 = s->energy().total();
    double maxRot = 0.0;
    int bounces = 0;
    bool touching = false;
    while (s->time() < 0.3) {
        s->step();
        const bool now = s->contactStats().wallContacts > 0;
        bounces += now && !touching;
        touching = now;
        maxRot = std::max(maxRot, s->energy().rotational);
    }
    EXPECT_GE(bounces, 5);
    EXPECT_GT(maxRot, 1e-3 * E0) << "off-centre impacts must spin it";
    EXPECT_LT(std::abs(s->energy().total() - E0) / E0, 1e-3); // measured: see docs
    std::cout << "elastic bounces: energy error " << std::abs(s->energy().total() - E0) / E0
              << " after " << bounces << " bounces\n";
}

TEST(SuperquadricMotion, TimeStepAllowsForOffCentreImpacts) {
    // a corner blow meets less inertia than the mass: the step must resolve that collision
    auto s = grainOverFloor(0.5, 0.5, Quat::Identity(), Vec3(0, 0, 0.01));
    const ParticleStore& p = s->particles;
    const double mEff = collisionMass(p, 0);
    EXPECT_LT(mEff, p.mass[0]);
    EXPECT_GT(mEff, 0.0);
    // against blows at 2e5 random surface points along their normals: never heavier than the
    // lightest of them (a safe step), and within 2 % of it (not needlessly small)
    const Vec3 I = p.principalInertia(0);
    const Superquadric& shape = p.shapes[0].geometry;
    std::mt19937_64 rng(8);
    std::normal_distribution<double> nd(0.0, 1.0);
    double lightest = p.mass[0];
    for (int k = 0; k < 200000; ++k) {
        const Vec3 n = Vec3(nd(rng), nd(rng), nd(rng)).normalized();
        const Vec3 lever = shape.support(n).cross(n);
        lightest = std::min(lightest,
                            1.0 / (p.invMass[0] + lever.cwiseProduct(lever).dot(I.cwiseInverse())));
    }
    EXPECT_LE(mEff, lightest);
    EXPECT_GT(mEff, 0.98 * lightest);
    // and above the crude bound |x cross n| <= bounding radius, I >= its smallest moment
    EXPECT_GT(mEff, 1.0 / (p.invMass[0] + std::pow(p.radius[0], 2) / I.minCoeff()));
    // the time step uses it for grain-grain (m* = mEff / 2) and grain-wall (m* = mEff) pairs
    const double R = p.radius[0];
    const double want = std::min(s->law(0, 0)->collisionTime(0.5 * mEff, 0.5 * R, 1.0),
                                 s->law(0, 1)->collisionTime(mEff, R, 1.0));
    EXPECT_NEAR(s->minCollisionTime(1.0), want, 1e-12 * want);
    EXPECT_LT(want, s->law(0, 1)->collisionTime(0.5 * p.mass[0], 0.5 * R, 1.0));
}

TEST(SuperquadricMotion, DampedBouncesCloseTheEnergyBooks) {
    // dissipation booked per contact (normal and tangential dashpots, friction) plus what is left
    // equals what it started with, for an asymmetric body rocking to rest. Closure is first
    // order in dt here (measured 1.4e-3 at t_c/150 of the shape's shortest collision).
    auto s = grainOverFloor(0.6, 0.4, tilted(0.7, Vec3(0.3, 1, 0.2)), Vec3(0, 0, 0.006), 150, true);
    s->trackEnergy = true;
    s->initialise();
    const double E0 = s->energy().total();
    double worst = 0.0;
    while (s->time() < 0.25) {
        s->step();
        const EnergyBudget e = s->energy();
        worst = std::max(worst, std::abs(e.total() + e.tally.dissipated() - E0) / E0);
    }
    const EnergyBudget e = s->energy();
    EXPECT_GT(e.tally.dissipated(), 0.3 * E0) << "it must have bounced and lost energy";
    EXPECT_LT(worst, 2e-3);
    std::cout << "energy books: worst closure " << worst << " of the initial energy\n";
}
