// ctest-label: unit
// Support functions of superquadrics and the convex narrow phase built on them: the closed form
// against a brute-force search of the surface, the curvature tensor against differences of the
// support point, and the contact (overlap, normal) of 10^4 random pairs against a brute-force
// global minimisation over all directions.
#include "ShapeContactReference.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace dem;
using namespace dem::reference;

TEST(SupportFunction, AgreesWithTheSupportPointAndABruteForceSurfaceSearch) {
    std::mt19937_64 rng(11);
    for (int k = 0; k < 60; ++k) {
        const Superquadric s = randomShape(rng, 0.002);
        const Vec3 d = randomUnit(rng);
        const SupportValue v = superquadricSupport(s, d);
        EXPECT_NEAR((v.point - s.support(d)).norm(), 0.0, 1e-12 * 0.002);
        EXPECT_NEAR(v.h, v.point.dot(d), 1e-15);
        EXPECT_NEAR(s.insideFunction(v.point), 1.0, 1e-10);
        // the closed form is the true maximum over the surface (never below the search)
        const double brute = bruteSupport(s, d);
        EXPECT_NEAR(v.h, brute, 1e-9 * 0.002)
            << "shape " << s.halfAxes.transpose() << " n " << s.n1 << " " << s.n2;
        EXPECT_GE(v.h, brute - 1e-15);
    }
}

TEST(SupportFunction, HessianIsTheDerivativeOfTheSupportPoint) {
    std::mt19937_64 rng(12);
    for (int k = 0; k < 60; ++k) {
        const Superquadric s = randomShape(rng, 0.002);
        const Vec3 d = randomUnit(rng);
        const SupportValue v = superquadricSupport(s, d);
        // the support point is homogeneous of degree 0 in d: d is in the Hessian's kernel
        EXPECT_LT((v.hessian * d).norm(), 1e-9 * v.hessian.norm());
        EXPECT_LT((v.hessian - v.hessian.transpose()).norm(), 1e-12 * v.hessian.norm());
        const double eps = 1e-6;
        for (int c = 0; c < 3; ++c) {
            const Vec3 e = Vec3::Unit(c);
            // unnormalised directions: support() accepts any length
            const Vec3 fd = (s.support(d + eps * e) - s.support(d - eps * e)) / (2 * eps);
            EXPECT_LT((fd - v.hessian.col(c)).norm(), 1e-5 * v.hessian.norm())
                << "column " << c << " shape n " << s.n1 << " " << s.n2;
        }
        // positive semidefinite (convexity)
        Eigen::SelfAdjointEigenSolver<Mat3> es(v.hessian);
        EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12 * v.hessian.norm());
    }
}

TEST(SupportFunction, SphereAndEllipsoidLimits) {
    const double R = 0.003;
    const Superquadric ball = Superquadric::uniform(R, R, R, 2.0);
    const Vec3 d = Vec3(0.3, -0.5, 0.8).normalized();
    const SupportValue v = superquadricSupport(ball, d);
    const SupportValue ref = sphereSupport(R, d);
    EXPECT_NEAR(v.h, R, 1e-16);
    EXPECT_LT((v.point - ref.point).norm(), 1e-16);
    EXPECT_LT((v.hessian - ref.hessian).norm(), 1e-15);
    // ellipsoid: h = |D d|, point = D^2 d / h
    const Vec3 ax(0.004, 0.002, 0.001);
    const SupportValue e =
        superquadricSupport(Superquadric::uniform(ax.x(), ax.y(), ax.z(), 2.0), d);
    const Vec3 Dd = ax.cwiseProduct(d);
    EXPECT_NEAR(e.h, Dd.norm(), 1e-18);
    EXPECT_LT((e.point - ax.cwiseProduct(Dd) / Dd.norm()).norm(), 1e-18);
}

TEST(ShapeContact, SphereShapedSuperquadricsMatchTheSpherePath) {
    const double R1 = 0.002, R2 = 0.0015;
    const Superquadric s1 = Superquadric::uniform(R1, R1, R1, 2.0);
    const Superquadric s2 = Superquadric::uniform(R2, R2, R2, 2.0);
    std::mt19937_64 rng(3);
    for (int k = 0; k < 200; ++k) {
        ContactBody a{Vec3(0.01, 0.02, 0.0), randomRotation(rng), &s1, R1};
        const Vec3 dir = randomUnit(rng);
        const double overlap = 1e-5 * (1 + k % 7);
        ContactBody b{a.x + (R1 + R2 - overlap) * dir, randomRotation(rng), &s2, R2};
        // the sphere path: normal along the centre line, overlap rs - dist, point mid-overlap
        const Vec3 n = (a.x - b.x).normalized();
        const double dist = (a.x - b.x).norm();
        const double ov = R1 + R2 - dist;
        const Vec3 point = a.x - (R1 - 0.5 * ov) * n;
        for (const Vec3& guess : {Vec3(Vec3::Zero()), randomUnit(rng)}) {
            const ShapeContact c = shapeContact(a, b, guess);
            ASSERT_TRUE(c.touching);
            EXPECT_FALSE(c.unresolved);
            EXPECT_NEAR(c.overlap / ov, 1.0, 1e-9);
            EXPECT_LT((c.normal - n).norm(), 1e-9);
            EXPECT_LT((c.point - point).norm(), 1e-9 * R1);
        }
        // and a true sphere against the superquadric gives the same
        ContactBody sphere{b.x, Mat3::Identity(), nullptr, R2};
        const ShapeContact cs = shapeContact(a, sphere, Vec3::Zero());
        EXPECT_NEAR(cs.overlap / ov, 1.0, 1e-9);
        EXPECT_LT((cs.normal - n).norm(), 1e-9);
    }
}

TEST(ShapeContact, RandomPairsAgreeWithABruteForceSearch) {
    // a quick sample; test_shape_contact_validation runs 10^4 pairs and 10:1 sizes
    const reference::PairBatch r = reference::compareRandomPairs(300, 2024, 0.002, 1.0 / 3.0);
    reference::expectAgreement(r);
}

TEST(ShapeContact, LastStepOnTheModelAgreesWithAnEvaluatedOne) {
    // persisting contacts: converge a pair, turn and shift one body a little (one bed step's
    // worth), then warm-start from the old normal with and without the model step
    std::mt19937_64 rng(31);
    const double size = 0.002;
    ShapeContactSettings evaluated;
    evaluated.modelTolerance = 0.0;
    int modelSteps = 0, touching = 0;
    double worstOverlap = 0, worstG = 0, worstPoint = 0;
    for (int k = 0; k < 300; ++k) {
        const Superquadric si = randomShape(rng, size), sj = randomShape(rng, size);
        ContactBody a{Vec3::Zero(), randomRotation(rng), &si, shapeProperties(si).boundingRadius};
        ContactBody b{Vec3::Zero(), randomRotation(rng), &sj, shapeProperties(sj).boundingRadius};
        const Vec3 line = randomUnit(rng);
        const double reach = superquadricSupport(si, a.rotation.transpose() * line).h +
                             superquadricSupport(sj, -(b.rotation.transpose() * line)).h;
        b.x = (reach - 0.1 * size) * line;
        const ShapeContact before = shapeContact(a, b, Vec3::Zero(), evaluated);
        if (!before.touching) continue;
        b.rotation = Eigen::AngleAxisd(2e-5, randomUnit(rng)).toRotationMatrix() * b.rotation;
        b.x += 1e-6 * size * randomUnit(rng);
        const ShapeContact full = shapeContact(a, b, -before.normal, evaluated);
        const ShapeContact model = shapeContact(a, b, -before.normal);
        ASSERT_TRUE(full.touching && model.touching);
        ++touching;
        modelSteps += model.modelStep;
        worstOverlap = std::max(worstOverlap, std::abs(model.overlap - full.overlap) / size);
        worstG =
            std::max(worstG, std::abs(PairFunction{a, b}(-model.normal) - full.overlap) / size);
        if (si.n1 == 2.0 && si.n2 == 2.0 && sj.n1 == 2.0 && sj.n2 == 2.0) // smooth: a sharp point
            worstPoint = std::max(worstPoint, (model.point - full.point).norm() / size);
    }
    std::printf("touching %d, model steps %d, worst overlap %.1e, g at normal %.1e, point %.1e\n",
                touching, modelSteps, worstOverlap, worstG, worstPoint);
    EXPECT_GT(touching, 100);
    EXPECT_GT(modelSteps, touching / 4) << "the model step is taken for most persisting contacts";
    // the model's errors are of the cube (g) and square (points) of a step below ~1e-5 rad
    EXPECT_LT(worstOverlap, 1e-12);
    EXPECT_LT(worstG, 1e-12);
    EXPECT_LT(worstPoint, 1e-9);
}
