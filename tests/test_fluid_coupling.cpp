// The DEM side of fluid coupling (demCore/src/fluid): particle volumes (a superquadric's own),
// sample points that fill the true shape (void fraction sampling), and fluid loads that the DEM
// applies at every step until they are replaced.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "fluid/FluidCoupling.hpp"
#include "shapes/Superquadric.hpp"

#include <gtest/gtest.h>

using namespace dem;

TEST(FluidCoupling, VolumesAreTheShapesOwn) {
    ParticleStore p;
    p.addSphere(0, 0, 0.002, 2500.0, Vec3::Zero());
    Superquadric s;
    s.halfAxes = Vec3(0.004, 0.002, 0.001);
    s.n1 = s.n2 = 2.0; // an ellipsoid: V = 4/3 pi a b c
    p.addSuperquadric(1, 0, s, 2500.0, Vec3::Zero(), Quat::Identity());
    EXPECT_NEAR(particleVolume(p, 0), 4.0 / 3.0 * kPi * 8e-9, 1e-20);
    EXPECT_NEAR(particleVolume(p, 1), 4.0 / 3.0 * kPi * 0.004 * 0.002 * 0.001, 1e-6 * 3.35e-8);
    // not the bounding sphere's
    EXPECT_LT(particleVolume(p, 1), 0.2 * 4.0 / 3.0 * kPi * std::pow(p.radius[1], 3));
}

TEST(FluidCoupling, SamplePointsFillTheTrueShapeAndTurnWithIt) {
    ParticleStore p;
    Superquadric s;
    s.halfAxes = Vec3(0.004, 0.0025, 0.0015);
    s.n1 = 4.0, s.n2 = 6.0; // blocky
    const Quat q(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
    const Vec3 x(0.1, -0.2, 0.3);
    p.addSuperquadric(0, 0, s, 2500.0, x, q);
    for (const int perAxis : {3, 10, 30}) {
        std::vector<Vec3> pts;
        const std::size_t n = volumeSamplePoints(p, 0, perAxis, pts);
        ASSERT_EQ(n, pts.size());
        // every point inside the body, in its own frame
        for (const Vec3& w : pts)
            ASSERT_LE(s.insideFunction(q.conjugate() * (w - x)), 1.0 + 1e-12) << perAxis;
        // and as many as the lattice cells of the true volume: the count times a cell's volume
        // tends to the shape's volume (the lattice's surface error falls with perAxis: 15 % at
        // 10 points across, 4 of them over the thin axis, under 3 % at 30)
        const double h = 2.0 * 0.004 / perAxis;
        int nc[3];
        for (int k = 0; k < 3; ++k)
            nc[k] = std::max(1, static_cast<int>(std::lround(2.0 * s.halfAxes[k] / h)));
        const double cell = 8.0 * s.halfAxes.prod() / (nc[0] * nc[1] * nc[2]);
        const double V = particleVolume(p, 0);
        if (perAxis >= 10) {
            EXPECT_NEAR(n * cell, V, (perAxis == 10 ? 0.2 : 0.03) * V) << perAxis;
        }
        // the points' centroid is the body's centre (a symmetric shape)
        Vec3 mean = Vec3::Zero();
        for (const Vec3& w : pts)
            mean += w / double(n);
        EXPECT_LT((mean - x).norm(), 1e-12) << perAxis;
    }
    // a sphere too; and with one point across, a body however thin gets just its centre
    ParticleStore ps;
    ps.addSphere(0, 0, 0.001, 2500.0, Vec3(1, 2, 3));
    std::vector<Vec3> pts;
    EXPECT_EQ(volumeSamplePoints(ps, 0, 3, pts), 19u); // a 3^3 lattice less its 8 corners
    Superquadric thin;
    thin.halfAxes = Vec3(0.004, 0.004, 1e-5);
    ParticleStore pt;
    pt.addSuperquadric(0, 0, thin, 2500.0, Vec3(0, 0, 0), Quat::Identity());
    std::vector<Vec3> one;
    ASSERT_EQ(volumeSamplePoints(pt, 0, 1, one), 1u);
    EXPECT_EQ(one[0], Vec3::Zero());
}

TEST(FluidCoupling, OneLatticePerShapeGivesEveryParticlesPoints) {
    // the unit sphere's lattice, scaled by a radius, turned and moved, is the lattice of that
    // sphere (round-off apart); its pitch and spread are the lattice's own: 3 across a sphere
    // of radius r puts points at 0 and +-2r/3, and the farthest kept ones (two coordinates
    // off zero) at 2 sqrt(2) r / 3
    const SampleLattice unit = sampleLattice(Vec3::Ones(), nullptr, 3);
    EXPECT_EQ(unit.offsets.size(), 19u);
    EXPECT_NEAR(unit.pitch, 2.0 / 3.0, 1e-15);
    EXPECT_NEAR(unit.spread, 2.0 * std::sqrt(2.0) / 3.0, 1e-15);
    ParticleStore p;
    const double r = 0.0013;
    const Vec3 x(0.3, -0.1, 0.2);
    p.addSphere(0, 0, r, 2500.0, x);
    p.q[0] = Quat(Eigen::AngleAxisd(1.1, Vec3(0.3, 1, -0.4).normalized()));
    std::vector<Vec3> pts;
    ASSERT_EQ(volumeSamplePoints(p, 0, 3, pts), unit.offsets.size());
    const Mat3 R = p.q[0].toRotationMatrix();
    for (std::size_t k = 0; k < pts.size(); ++k)
        EXPECT_LT((pts[k] - (x + R * (r * unit.offsets[k]))).norm(), 1e-15) << k;
    // a superquadric's: every offset inside, none farther than its spread, and the spread
    // reached; finer lattices have more points
    Superquadric s;
    s.halfAxes = Vec3(0.003, 0.002, 0.001);
    s.n1 = 4.0, s.n2 = 2.0;
    std::size_t before = 0;
    for (const int perAxis : {2, 5, 9}) {
        const SampleLattice l = sampleLattice(s.halfAxes, &s, perAxis);
        EXPECT_GT(l.offsets.size(), before) << perAxis;
        before = l.offsets.size();
        double far = 0;
        for (const Vec3& o : l.offsets) {
            EXPECT_LE(s.insideFunction(o), 1.0) << perAxis;
            far = std::max(far, o.norm());
        }
        EXPECT_EQ(far, l.spread) << perAxis;
        EXPECT_NEAR(l.pitch, 0.006 / perAxis, 1e-18) << perAxis;
    }
}

TEST(FluidCoupling, LoadsActEveryStepUntilReplaced) {
    // a free sphere with a held fluid force F accelerates at F/m (no gravity) from the step
    // after the load is set, exactly; replacing the load by its opposite brings it back to rest
    // exactly (each load acts over exactly the steps it was set for)
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.3);
    s->particles.addSphere(0, 0, 0.001, 2500.0, Vec3::Zero());
    s->dt = 1e-5;
    s->skin = 1e-4;
    s->initialise();
    const double m = s->particles.mass[0];
    const Vec3 F(1e-4, -2e-4, 5e-5);
    setFluidLoads(s->particles, {F}, {Vec3::Zero()});
    EXPECT_NEAR((totalFluidForce(s->particles) - F).norm(), 0.0, 1e-18);
    for (int k = 0; k < 1000; ++k)
        s->step();
    const Vec3 v = s->particles.v[0];
    EXPECT_NEAR((v - F / m * s->time()).norm(), 0.0, 1e-9 * (F / m).norm());
    setFluidLoads(s->particles, {Vec3(-F)}, {Vec3::Zero()});
    for (int k = 0; k < 1000; ++k)
        s->step();
    EXPECT_LT(s->particles.v[0].norm(), 1e-9 * v.norm() + 1e-15);
    // a load list of the wrong size is refused
    EXPECT_THROW(setFluidLoads(s->particles, {}, {}), RunError);
}
