// ctest-label: unit
// Contact laws against analytical solutions and published benchmarks (Chung & Ooi 2011).
#include "TestSupport.hpp"

#include "contact/ContactBatch.hpp"
#include "contact/Restitution.hpp"
#include "contact/TangentialSpring.hpp"
#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "laws/CommonContactParams.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>

using namespace dem;
using demtest::makeSim;

namespace {

struct CollisionResult {
    double restitution;
    double duration;
    double maxForce;
    double maxOverlap;
    Vec3 vAfter, omegaAfter;
};

/// Two equal spheres approach head-on at +-v along x; returns measured outcome.
CollisionResult headOn(Simulation& s, double r, double v, double stepsPerCollision) {
    s.particles.addSphere(0, 0, r, s.materials[0].density, Vec3(-r - 1e-9, 0, 0), Vec3(v, 0, 0));
    s.particles.addSphere(1, 0, r, s.materials[0].density, Vec3(r + 1e-9, 0, 0), Vec3(-v, 0, 0));
    const double m = s.particles.mass[0];
    const double tc = s.law(0, 0)->collisionTime(0.5 * m, 0.5 * r, 2 * v);
    s.dt = tc / stepsPerCollision;
    s.skin = 0.1 * r;
    s.initialise();
    CollisionResult out{0, 0, 0, 0, {}, {}};
    int contactSteps = 0;
    for (int k = 0; k < 20 * stepsPerCollision; ++k) {
        s.step();
        const double f = s.particles.force[0].norm();
        if (f > 0) ++contactSteps;
        out.maxForce = std::max(out.maxForce, f);
        out.maxOverlap =
            std::max(out.maxOverlap, 2 * r - (s.particles.x[1] - s.particles.x[0]).norm());
        if (contactSteps > 0 && f == 0 && (s.particles.x[1] - s.particles.x[0]).norm() > 2 * r)
            break;
    }
    out.duration = contactSteps * s.dt;
    out.restitution = (s.particles.v[1].x() - s.particles.v[0].x()) / (2 * v);
    out.vAfter = s.particles.v[0];
    out.omegaAfter = s.particles.omega[0];
    return out;
}

} // namespace

TEST(Restitution, ClampedLinearInversionIsExact) {
    for (double e : {0.01, 0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0}) {
        const double z = linearDampingRatio(e);
        EXPECT_NEAR(clampedLinearCollision(z).restitution, e, 1e-10) << "e = " << e;
    }
    // the clamped law needs more damping than the textbook formula for the same e
    EXPECT_GT(linearDampingRatio(0.1), linearDampingRatioUnclamped(0.1) * 1.0);
    // undamped: duration pi / omega0
    EXPECT_NEAR(clampedLinearCollision(0.0).omega0Duration, M_PI, 1e-12);
}

TEST(Restitution, HertzElasticDimensionlessCollision) {
    // Elastic Hertz: max overlap (5/4)^(2/5) in units of v0 T and duration 2.9432 times that
    // (Johnson 1985, Contact Mechanics, sec. 11.4)
    const HertzCollision h = dimensionlessHertzCollision(0.0);
    EXPECT_NEAR(h.restitution, 1.0, 1e-6);
    EXPECT_NEAR(h.maxOverlap, std::pow(1.25, 0.4), 1e-5);
    EXPECT_NEAR(h.duration, 2.9432 * std::pow(1.25, 0.4), 1e-3);
    // the damping found for a restitution gives it back to the root finder's tolerance (the
    // integration's own error is the same in both directions, so it cancels)
    for (double e : {0.05, 0.2, 0.5, 0.8, 0.9, 0.99})
        EXPECT_NEAR(dimensionlessHertzCollision(hertzDampingAlpha(e)).restitution, e, 1e-10);
}

class LinearHeadOn : public ::testing::TestWithParam<double> {};

TEST_P(LinearHeadOn, RestitutionAndDurationMatchInput) {
    // measured restitution equals the input and the contact lasts the analytic t_c, within 1 %
    const double e = GetParam();
    auto s = makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e5, e, 0.0);
    const double r = 0.005;
    const CollisionResult c = headOn(*s, r, 1.0, 400);
    const double m = s->particles.mass[0];
    const double tc = s->law(0, 0)->collisionTime(0.5 * m, 0.5 * r, 2.0);
    EXPECT_NEAR(c.restitution, e, 0.01 * e);
    EXPECT_NEAR(c.duration, tc, 0.01 * tc);
}
INSTANTIATE_TEST_SUITE_P(RestitutionRange, LinearHeadOn,
                         ::testing::Values(0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.95));

TEST(HertzMindlin, ChungOoiTest1TwoGlassSpheres) {
    // two glass spheres R = 10 mm at +-10 m/s, E = 48 GPa, nu = 0.2, rho = 2800, elastic:
    // Fmax = 10.70 kN, max overlap 274 um, t_c 40.3 us
    auto s = makeSim(2800.0, 4.8e10, 0.2);
    HertzMindlinParams p;
    p.common.restitution = 1.0;
    p.common.friction = 0.0;
    p.effYoungs = effectiveYoungs(s->materials[0], s->materials[0]);
    p.effShear = effectiveShear(s->materials[0], s->materials[0]);
    s->setLaw(0, 0, std::make_unique<HertzMindlin>(p));
    const CollisionResult c = headOn(*s, 0.010, 10.0, 400);
    EXPECT_NEAR(c.maxForce, 10.70e3, 0.02 * 10.70e3);
    EXPECT_NEAR(c.maxOverlap, 274e-6, 0.02 * 274e-6);
    EXPECT_NEAR(c.duration, 40.3e-6, 0.02 * 40.3e-6);
    EXPECT_NEAR(c.restitution, 1.0, 0.01);
}

TEST(HertzMindlin, ChungOoiTest2AluminiumSphereOnWall) {
    // Al sphere R = 0.1 m onto a rigid wall at 0.2 m/s, E = 70 GPa, nu = 0.3, rho = 2699:
    // Fmax = 11.37 kN, max overlap 49.7 um
    auto s = makeSim(2699.0, 7.0e10, 0.3);
    HertzMindlinParams p;
    p.common.restitution = 1.0;
    p.common.friction = 0.0;
    // rigid wall: only the sphere deforms
    p.effYoungs = 7.0e10 / (1 - 0.09);
    p.effShear = 7.0e10 / (2 * (1 + 0.3)) / (2 - 0.3);
    s->setLaw(0, 1, std::make_unique<HertzMindlin>(p));
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    const double R = 0.1;
    s->particles.addSphere(0, 0, R, 2699.0, Vec3(0, 0, R + 1e-9), Vec3(0, 0, -0.2));
    const double tc = s->law(0, 1)->collisionTime(s->particles.mass[0], R, 0.2);
    s->dt = tc / 400;
    s->skin = 0.01;
    s->initialise();
    double fMax = 0, dMax = 0;
    for (int k = 0; k < 2000; ++k) {
        s->step();
        fMax = std::max(fMax, s->particles.force[0].norm());
        dMax = std::max(dMax, R - s->particles.x[0].z());
    }
    EXPECT_NEAR(fMax, 11.37e3, 0.02 * 11.37e3);
    EXPECT_NEAR(dMax, 49.7e-6, 0.02 * 49.7e-6);
    EXPECT_NEAR(s->particles.v[0].z(), 0.2, 0.002);
}

class ObliqueSliding : public ::testing::TestWithParam<double> {};

TEST_P(ObliqueSliding, ReboundSpinAndTangentialRestitution) {
    // Chung & Ooi test 4: alumina sphere R = 2.55 mm, E = 380 GPa, nu = 0.23, rho = 4000,
    // |v| = 3.9 m/s at angle theta from the normal onto a rigid wall, mu = 0.092.
    // Above ~32.5 deg it slides throughout: omega = -5 mu (1+e) vn / (2R) and
    // vt'/vt = 1 - mu (1+e) / tan(theta).
    const double thetaDeg = GetParam();
    const double th = thetaDeg * M_PI / 180.0;
    const double R = 2.55e-3, v = 3.9, mu = 0.092, e = 0.98;
    auto s = makeSim(4000.0, 3.8e11, 0.23);
    HertzMindlinParams p;
    p.common.restitution = e;
    p.common.friction = mu;
    p.effYoungs = 3.8e11 / (1 - 0.23 * 0.23);
    p.effShear = 3.8e11 / (2 * (1 + 0.23)) / (2 - 0.23);
    s->setLaw(0, 1, std::make_unique<HertzMindlin>(p));
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    const double vn = v * std::cos(th), vt = v * std::sin(th);
    s->particles.addSphere(0, 0, R, 4000.0, Vec3(0, 0, R + 1e-9), Vec3(vt, 0, -vn));
    const double tc = s->law(0, 1)->collisionTime(s->particles.mass[0], R, vn);
    s->dt = tc / 400;
    s->skin = 1e-4;
    s->initialise();
    for (int k = 0; k < 4000; ++k)
        s->step();
    ASSERT_GT(s->particles.x[0].z(), R);                          // left the wall
    const double omegaExpected = 5 * mu * (1 + e) * vn / (2 * R); // about -y for motion along +x
    EXPECT_NEAR(s->particles.omega[0].y(), omegaExpected, 0.02 * omegaExpected);
    const double etExpected = 1 - mu * (1 + e) / std::tan(th);
    EXPECT_NEAR(s->particles.v[0].x() / vt, etExpected, 0.02 * etExpected);
    EXPECT_NEAR(s->particles.v[0].z() / vn, e, 0.01 * e);
}
INSTANTIATE_TEST_SUITE_P(ChungOoiTest4, ObliqueSliding, ::testing::Values(40.0, 50.0, 60.0, 75.0));

TEST(RollingResistance, ConstantTorqueDeceleratesRollingSphere) {
    // A sphere rolling without slip on a plane under a constant resistive couple mu_r R m g
    // decelerates at a = (5/7) mu_r g.
    auto s = makeSim(2500.0);
    const double mur = 0.05, R = 0.01;
    demtest::setLinearLaw(*s, 1e6, 0.5, 0.8, mur);
    s->gravity = Vec3(0, 0, -9.81);
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    const double m = sphereMass(R, 2500.0);
    const double sag = m * 9.81 / 1e6;
    s->particles.addSphere(0, 0, R, 2500.0, Vec3(0, 0, R - sag), Vec3(1.0, 0, 0),
                           Vec3(0, 1.0 / R, 0));
    s->dt = s->law(0, 1)->collisionTime(m, R, 1) / 50;
    s->skin = 1e-3;
    s->initialise();
    const double T = 0.5;
    const int n = static_cast<int>(T / s->dt);
    for (int k = 0; k < n; ++k)
        s->step();
    const double a = (1.0 - s->particles.v[0].x()) / (n * s->dt);
    EXPECT_NEAR(a, 5.0 / 7.0 * mur * 9.81, 0.02 * 5.0 / 7.0 * mur * 9.81);
}

TEST(PairForces, NewtonsThirdLawAndMomentum) {
    // an oblique, frictional, spinning collision conserves linear and angular momentum
    auto s = makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e5, 0.6, 0.4, 0.02);
    const double r = 0.004;
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(-r, 0.3 * r, 0), Vec3(1, 0.2, 0), Vec3(0, 0, 50));
    s->particles.addSphere(1, 0, 1.5 * r, 2500.0, Vec3(1.6 * r, 0, 0.1 * r), Vec3(-1, 0, 0.3),
                           Vec3(20, 0, 0));
    s->dt = 1e-6;
    s->skin = r;
    auto momentum = [&] {
        Vec3 P = Vec3::Zero(), L = Vec3::Zero();
        for (std::size_t i = 0; i < 2; ++i) {
            const Vec3 pi = s->particles.mass[i] * s->particles.v[i];
            P += pi;
            L += s->particles.x[i].cross(pi) + s->particles.omega[i] / s->particles.invInertia[i];
        }
        return std::make_pair(P, L);
    };
    s->initialise();
    const auto [P0, L0] = momentum();
    bool touched = false;
    for (int k = 0; k < 3000; ++k) {
        s->step();
        touched |= s->contactStats().contacts > 0;
        EXPECT_LT((s->particles.force[0] + s->particles.force[1]).norm(), 1e-9);
    }
    ASSERT_TRUE(touched);
    const auto [P1, L1] = momentum();
    EXPECT_LT((P1 - P0).norm(), 1e-12 * (1 + P0.norm()));
    EXPECT_LT((L1 - L0).norm(), 1e-10 * (1 + L0.norm()));
}

// The two tangential caps, against the force written out by hand. A contact whose spring alone
// is below mu Fn but whose spring plus dashpot is above it slides under the default cap (|Ft| =
// mu Fn, along spring + dashpot) and sticks under LIGGGHTS' (Ft = spring + dashpot, above mu
// Fn); one whose spring alone is above mu Fn slides under both, and LIGGGHTS' then puts the
// force along the spring, without the dashpot. The batched lanes give the scalar step's force
// and spring in every case.
TEST(TangentialCap, SpringOnlyCapsTheSpringAndAddsTheDashpotWhileSticking) {
    const double kt = 1e4, ct = 0.5, dt = 1e-5, fnLimit = 1.0;
    ContactGeometry g;
    g.normal = Vec3::UnitZ();
    g.overlap = 1e-5;
    g.vRel = Vec3(2.0, 0.0, 0.0); // tangential slip, along x
    auto step = [&](const Vec3& xi0, bool springOnly, Vec3& xi) {
        ContactHistory h;
        h.tangentialSpring = xi0;
        ContactForce f;
        f.normalForce = 2.0;
        tangentialSpringStep(g, kt, ct, fnLimit, dt, h, f, springOnly);
        xi = h.tangentialSpring;
        // the lanes' version of the same step, from the same spring
        SphereContactBatch b;
        b.n = 1;
        b.nx[0] = 0, b.ny[0] = 0, b.nz[0] = 1;
        b.vx[0] = g.vRel.x(), b.vy[0] = g.vRel.y(), b.vz[0] = g.vRel.z();
        b.sx[0] = xi0.x(), b.sy[0] = xi0.y(), b.sz[0] = xi0.z();
        // spring kn*overlap chosen so that the lane's Fn is 2 (no normal dashpot: vn = 0)
        if (springOnly)
            springDashpotLane<true>(b, 0, 2.0, 0.0, 0.0, kt, ct, 0.5 * fnLimit, dt);
        else
            springDashpotLane<false>(b, 0, 2.0, 0.0, 0.0, kt, ct, 0.5 * fnLimit, dt);
        EXPECT_NEAR(b.fx[0], f.force.x(), 1e-14) << springOnly;
        EXPECT_NEAR(b.fy[0], f.force.y(), 1e-14) << springOnly;
        EXPECT_NEAR(b.sx[0], xi.x(), 1e-18) << springOnly;
        EXPECT_NEAR(b.sy[0], xi.y(), 1e-18) << springOnly;
        return f;
    };
    // after the step xi = (0.8, 0.2) 1e-4 m: spring (-0.8, -0.2) N (0.82 N), dashpot (-1, 0) N
    const Vec3 small(0.6e-4, 0.2e-4, 0.0);
    Vec3 xi;
    ContactForce total = step(small, false, xi);
    const Vec3 spring = -kt * (small + g.vRel * dt), damp = -ct * g.vRel;
    ASSERT_LT(spring.norm(), fnLimit);
    ASSERT_GT((spring + damp).norm(), fnLimit);
    EXPECT_TRUE(total.sliding);
    EXPECT_NEAR(total.force.norm(), fnLimit, 1e-12);
    EXPECT_LT((total.force - (spring + damp).normalized() * fnLimit).norm(), 1e-12);
    ContactForce liggghts = step(small, true, xi);
    EXPECT_FALSE(liggghts.sliding);
    EXPECT_LT((liggghts.force - (spring + damp)).norm(), 1e-12);
    EXPECT_GT(liggghts.force.norm(), 1.2 * fnLimit) << "sticking: the dashpot comes on top";
    EXPECT_LT((xi - (small + g.vRel * dt)).norm(), 1e-18) << "the spring is not reset";
    // a spring beyond the limit on its own: both slide; LIGGGHTS' force lies along the spring
    const Vec3 big(3e-4, 1e-4, 0.0);
    const Vec3 bigSpring = -kt * (big + g.vRel * dt);
    ASSERT_GT(bigSpring.norm(), fnLimit);
    ContactForce a = step(big, false, xi), b = step(big, true, xi);
    EXPECT_TRUE(a.sliding);
    EXPECT_TRUE(b.sliding);
    EXPECT_NEAR(b.force.norm(), fnLimit, 1e-12);
    EXPECT_LT((b.force - bigSpring.normalized() * fnLimit).norm(), 1e-12);
    EXPECT_LT((xi + b.force / kt).norm(), 1e-18) << "the spring carries the capped force";
    EXPECT_GT((a.force - b.force).norm(), 0.05) << "the default caps spring + dashpot instead";
}

// The case-file key: total (the default) or springOnly, anything else named in the error.
TEST(TangentialCap, CaseKeyChoosesTheCap) {
    const std::string base = "restitution: 0.5\nstiffness: 1e4\n";
    auto read = [&](const std::string& extra) {
        return readCommonContactParams(
            Dict(YAML::Load(base + extra), "dem.yaml", "interactions[0]"));
    };
    EXPECT_FALSE(read("").capSpringOnly);
    EXPECT_FALSE(read("tangentialCap: total\n").capSpringOnly);
    EXPECT_TRUE(read("tangentialCap: springOnly\n").capSpringOnly);
    try {
        read("tangentialCap: liggghts\n");
        FAIL() << "an unknown cap must be refused";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("tangentialCap"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("springOnly"), std::string::npos) << e.what();
    }
}
