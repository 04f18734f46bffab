// ctest-label: unit
// Pairs with superquadrics in the time step: a sphere-shaped superquadric collides exactly as the
// sphere path does; an isolated collision of two blocky grains with friction keeps total linear
// and angular momentum, with equal and opposite forces and no net moment; mixed sphere and
// superquadric pairs work; the narrow phase reports no failures.
#include "TestSupport.hpp"
#include "sim/PairSweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

/// Two bodies approaching with spin and an offset, so that the collision has tangential sliding
/// and sticking: either as spheres or as superquadrics with the given shapes (nullptr: sphere).
std::unique_ptr<Simulation> pair(const Superquadric* a, const Superquadric* b, double ra, double rb,
                                 double mu) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 2e4, 0.6, mu);
    const Vec3 xa(0, 0, 0), xb(ra + rb + 2e-4, 0.3 * rb, 0.1 * rb);
    const Vec3 va(0.4, 0.02, 0), vb(-0.3, 0, 0.05);
    const Vec3 wa(10, -20, 30), wb(-5, 15, 8);
    const Quat qa(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
    const Quat qb(Eigen::AngleAxisd(1.1, Vec3(-1, 0.5, 2).normalized()));
    if (a)
        s->particles.addSuperquadric(0, 0, *a, 2500.0, xa, qa, va, wa);
    else
        s->particles.addSphere(0, 0, ra, 2500.0, xa, va, wa);
    if (b)
        s->particles.addSuperquadric(1, 0, *b, 2500.0, xb, qb, vb, wb);
    else
        s->particles.addSphere(1, 0, rb, 2500.0, xb, vb, wb);
    s->dt = s->minCollisionTime(1.0) / 60.0;
    s->skin = 5e-4;
    return s;
}

/// Total angular momentum about the origin: orbital plus each body's spin.
Vec3 angularMomentum(const ParticleStore& p) {
    Vec3 L = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Mat3 R = p.q[i].toRotationMatrix();
        const Mat3 I = R * p.principalInertia(i).asDiagonal() * R.transpose();
        L += p.mass[i] * p.x[i].cross(p.v[i]) + I * p.omega[i];
    }
    return L;
}

Vec3 linearMomentum(const ParticleStore& p) {
    Vec3 P = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
        P += p.mass[i] * p.v[i];
    return P;
}

} // namespace

TEST(SuperquadricPairs, SphereShapedSuperquadricsCollideLikeSpheres) {
    const double ra = 0.002, rb = 0.0015;
    const Superquadric ba = Superquadric::uniform(ra, ra, ra, 2.0);
    const Superquadric bb = Superquadric::uniform(rb, rb, rb, 2.0);
    auto spheres = pair(nullptr, nullptr, ra, rb, 0.5);
    auto shaped = pair(&ba, &bb, ra, rb, 0.5);
    // the same step (the shapes' masses agree to round-off, so do the collision times)
    shaped->dt = spheres->dt;
    spheres->initialise();
    shaped->initialise();
    bool touched = false;
    std::size_t narrowPhase = 0;
    for (int k = 0; k < 400; ++k) {
        spheres->step();
        shaped->step();
        const ParticleStore &p = spheres->particles, &q = shaped->particles;
        touched |= spheres->contactStats().contacts > 0;
        const double fScale = std::max(p.force[0].norm(), 1e-12);
        const double tScale = std::max(p.torque[0].norm(), 1e-15);
        for (std::size_t i = 0; i < 2; ++i) {
            ASSERT_LT((p.force[i] - q.force[i]).norm(), 1e-9 * fScale) << "step " << k;
            ASSERT_LT((p.torque[i] - q.torque[i]).norm(), 1e-9 * tScale) << "step " << k;
            ASSERT_LT((p.x[i] - q.x[i]).norm(), 1e-9 * ra) << "step " << k;
            ASSERT_LT((p.omega[i] - q.omega[i]).norm(), 1e-9 * p.omega[i].norm()) << "step " << k;
        }
        EXPECT_EQ(shaped->contactStats().shapeUnresolved, 0u);
        narrowPhase += shaped->contactStats().shapePairs;
    }
    EXPECT_TRUE(touched);
    EXPECT_GT(narrowPhase, 10u) << "the superquadric run took the narrow phase";
}

TEST(SuperquadricPairs, IsolatedCollisionsConserveMomentum) {
    const Superquadric blocky = Superquadric::uniform(0.003, 0.002, 0.0015, 6.0);
    const Superquadric cyl{Vec3(0.0015, 0.0015, 0.0025), 8.0, 2.0};
    const Superquadric* shapes[][2] = {{&blocky, &cyl}, {&blocky, nullptr}, {nullptr, &cyl}};
    for (const auto& sh : shapes) {
        auto s = pair(sh[0], sh[1], 0.003, 0.0025, 0.5);
        s->initialise();
        const ParticleStore& p = s->particles;
        const Vec3 P0 = linearMomentum(p), L0 = angularMomentum(p);
        const double Pscale = p.mass[0] * p.v[0].norm(), Lscale = L0.norm();
        std::size_t touching = 0;
        for (int k = 0; k < 3000; ++k) {
            s->step();
            touching += s->contactStats().contacts;
            // Newton's third law and no net moment, every step
            ASSERT_LT((p.force[0] + p.force[1]).norm(), 1e-12 * (p.force[0].norm() + 1e-30));
            const Vec3 moment =
                p.torque[0] + p.torque[1] + p.x[0].cross(p.force[0]) + p.x[1].cross(p.force[1]);
            ASSERT_LT(moment.norm(), 1e-10 * (p.force[0].norm() * 0.005 + 1e-30)) << "step " << k;
        }
        EXPECT_GT(touching, 10u) << "they collided";
        EXPECT_LT((linearMomentum(p) - P0).norm(), 1e-12 * Pscale);
        EXPECT_LT((angularMomentum(p) - L0).norm(), 1e-9 * Lscale);
        EXPECT_EQ(s->contactStats().shapeUnresolved, 0u);
        // and they separated again, moving apart
        EXPECT_GT((p.v[1] - p.v[0]).dot(p.x[1] - p.x[0]), 0.0);
    }
}

TEST(SuperquadricPairs, PairsKnownApartAreSkippedButNeverMissed) {
    // A pair found apart by a gap is not examined again until the bodies can have closed it
    // (PairSweep::travel). Every step, the sweep's verdict must match a cold narrow phase on the
    // current state: contact starts on the same step, and skips did happen before it.
    const Superquadric blocky = Superquadric::uniform(0.003, 0.002, 0.0015, 6.0);
    const Superquadric cyl{Vec3(0.0015, 0.0015, 0.0025), 8.0, 2.0};
    auto s = pair(&blocky, &cyl, 0.003, 0.0025, 0.5);
    s->particles.x[1].x() += 1.5e-3; // start further apart: many steps before they meet
    s->skin = 3e-3;                  // in the list all along (the bounding spheres overlap)
    s->initialise();
    const ParticleStore& p = s->particles;
    std::size_t skipped = 0, touchingSteps = 0, skippedBeforeContact = 0;
    for (int k = 0; k < 3000; ++k) {
        s->step();
        const ShapeContact ref =
            shapeContact(detail::contactBody(p, 0), detail::contactBody(p, 1), Vec3::Zero());
        const ContactStats& st = s->contactStats();
        ASSERT_EQ(st.contacts - st.wallContacts > 0, ref.touching) << "step " << k;
        skipped += st.shapeSkipped;
        touchingSteps += ref.touching;
        if (touchingSteps == 0) skippedBeforeContact = skipped;
    }
    EXPECT_GT(touchingSteps, 10u) << "they collided";
    EXPECT_GT(skippedBeforeContact, 100u) << "the approach was mostly skipped";
    EXPECT_GT(skipped, skippedBeforeContact) << "and the parting too";
}
