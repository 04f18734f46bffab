// ctest-label: unit
// The vector-lane kernels: exp2 and log2 of core/VectorMath.hpp against long double; the narrow
// phase's lanes (contact/SupportLanes.hpp) against the scalar support functions, batched
// contacts against one-at-a-time ones bit for bit, and no floating-point trap on any lane; the
// rotation lanes (particles/RotationLanes.hpp) against the scalar rigid-body step, and a free
// asymmetric body turned by them keeps its energy and angular momentum; the flat walls' support
// points in lanes (walls/FlatTouchBatch.hpp) against the scalar ones, batched against alone.
#include "ShapeContactReference.hpp"

#include "contact/SupportLanes.hpp"
#include "core/BatchIsa.hpp"
#include "core/VectorMath.hpp"
#include "particles/RigidRotation.hpp"
#include "particles/RotationLanes.hpp"
#include "shapes/SupportFunction.hpp"
#include "walls/FlatTouchBatch.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <random>
#include <vector>

using namespace dem;
using namespace dem::reference;

namespace {

/// |a - b| in units in the last place of b
double ulps(double a, long double b) {
    const double bd = static_cast<double>(b);
    const double ulp = std::nextafter(std::abs(bd), HUGE_VAL) - std::abs(bd);
    return static_cast<double>(std::abs(static_cast<long double>(a) - b)) / ulp;
}

} // namespace

TEST(VectorMath, Log2AndExp2AreWithinThreeUlps) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worstLog = 0, worstExp = 0;
    for (int k = 0; k < 200000; ++k) {
        // the support function's range: ratios in (0, 1], sums in [1, 3], and beyond
        const double x = std::exp2(-200.0 * u(rng)) * (1.0 + 3.0 * u(rng));
        const long double lx = std::log2(static_cast<long double>(x));
        if (lx != 0) worstLog = std::max(worstLog, ulps(log2Lanes(x), lx));
        const double y = -1000.0 + 2000.0 * u(rng);
        worstExp = std::max(worstExp, ulps(exp2Lanes(y), std::exp2(static_cast<long double>(y))));
    }
    EXPECT_LT(worstLog, 3.0);
    EXPECT_LT(worstExp, 3.0);
    // exact where the result is exact
    EXPECT_EQ(log2Lanes(1.0), 0.0);
    EXPECT_EQ(log2Lanes(0.5), -1.0);
    EXPECT_EQ(log2Lanes(1024.0), 10.0);
    EXPECT_EQ(exp2Lanes(0.0), 1.0);
    EXPECT_EQ(exp2Lanes(-3.0), 0.125);
    // beyond the normal range: finite, no trap (clamped)
    EXPECT_GT(exp2Lanes(-5000.0), 0.0);
    EXPECT_TRUE(std::isfinite(exp2Lanes(5000.0)));
}

TEST(VectorMath, AVectorisedLoopGivesTheScalarBits) {
    // the same arithmetic in any vector width: a loop over an array (which the compiler
    // vectorises) against calls one at a time that it cannot fuse (volatile)
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(1e-6, 1.0);
    std::vector<double> x(1024), y(1024);
    for (double& v : x)
        v = u(rng);
    for (std::size_t k = 0; k < x.size(); ++k)
        y[k] = exp2Lanes(1.3 * log2Lanes(x[k]));
    for (std::size_t k = 0; k < x.size(); ++k) {
        volatile double xv = x[k];
        const double one = exp2Lanes(1.3 * log2Lanes(xv));
        ASSERT_EQ(one, y[k]) << "at " << x[k];
    }
}

namespace {

ContactBody randomBody(std::mt19937_64& rng, const Superquadric* s, const Vec3& x) {
    if (!s) return {x, Mat3::Identity(), nullptr, 0.0015};
    const double r = s->halfAxes.maxCoeff() * 1.8; // a bound, as the store has it
    return {x, randomRotation(rng), s, r};
}

/// Body b's support along dir from the scalar functions: value, world point, curvature on t1, t2.
void scalarSupport(const ContactBody& b, const Vec3& dir, const Vec3& t1, const Vec3& t2, double& h,
                   Vec3& p, double c[3]) {
    if (!b.shape) {
        const SupportValue v = sphereSupport(b.radius, dir);
        h = v.h, p = v.point;
        c[0] = t1.dot(v.hessian * t1), c[1] = t1.dot(v.hessian * t2), c[2] = t2.dot(v.hessian * t2);
        return;
    }
    const SupportValue v = superquadricSupport(*b.shape, b.rotation.transpose() * dir);
    h = v.h;
    p = b.rotation * v.point;
    const Mat3 H = b.rotation * v.hessian * b.rotation.transpose();
    c[0] = t1.dot(H * t1), c[1] = t1.dot(H * t2), c[2] = t2.dot(H * t2);
}

/// n random shapes of size 2 mm with one exponent (what the lanes take)
std::vector<Superquadric> oneExponentShapes(std::mt19937_64& rng, int n) {
    std::vector<Superquadric> shapes;
    for (int k = 0; k < n; ++k) {
        Superquadric s = randomShape(rng, 0.002);
        s.n2 = s.n1;
        shapes.push_back(s);
    }
    return shapes;
}

} // namespace

TEST(SupportLanes, AgreeWithTheScalarSupportFunctions) {
    std::mt19937_64 rng(3);
    std::vector<Superquadric> shapes = oneExponentShapes(rng, 64);
    shapes.push_back(Superquadric::uniform(0.002, 0.0014, 0.001, 4.0));
    for (int round = 0; round < 40; ++round) {
        SupportLanes L;
        ContactBody bi[SupportLanes::kLanes], bj[SupportLanes::kLanes];
        const std::size_t n = 1 + round % SupportLanes::kLanes;
        for (std::size_t k = 0; k < n; ++k) {
            // some spheres, and some directions along a body axis (components exactly zero)
            const Superquadric* si = (k % 5 == 4) ? nullptr : &shapes[rng() % shapes.size()];
            const Superquadric* sj = (k % 7 == 6) ? nullptr : &shapes[rng() % shapes.size()];
            bi[k] = randomBody(rng, si, Vec3::Zero());
            bj[k] = randomBody(rng, sj, Vec3(0.003, 0.0, 0.0005));
            if (k % 3 == 2 && si) bi[k].rotation = Mat3::Identity();
            const Vec3 u = k % 3 == 2 ? Vec3::UnitX() : randomUnit(rng);
            for (int a = 0; a < 3; ++a)
                L.u[a][k] = u[a], L.d[a][k] = bj[k].x[a] - bi[k].x[a];
            setLaneBody(L, 0, k, bi[k]);
            setLaneBody(L, 1, k, bj[k]);
        }
        evaluateSupportLanes(L, n);
        for (std::size_t k = 0; k < n; ++k) {
            const Vec3 u(L.u[0][k], L.u[1][k], L.u[2][k]);
            const Vec3 t1(L.t[0][0][k], L.t[0][1][k], L.t[0][2][k]);
            const Vec3 t2(L.t[1][0][k], L.t[1][1][k], L.t[1][2][k]);
            EXPECT_NEAR(t1.dot(u), 0.0, 1e-15);
            EXPECT_NEAR(t2.dot(u), 0.0, 1e-15);
            EXPECT_NEAR(t1.norm(), 1.0, 1e-15);
            EXPECT_NEAR(t2.norm(), 1.0, 1e-15);
            double hi, hj, ci[3], cj[3];
            Vec3 pi, pj;
            scalarSupport(bi[k], u, t1, t2, hi, pi, ci);
            scalarSupport(bj[k], -u, t1, t2, hj, pj, cj);
            const double size = 0.002;
            const Vec3 d(L.d[0][k], L.d[1][k], L.d[2][k]);
            EXPECT_NEAR(L.g[k], hi + hj - d.dot(u), 1e-13 * size) << "lane " << k;
            EXPECT_LT((Vec3(L.p[0][0][k], L.p[0][1][k], L.p[0][2][k]) - pi).norm(), 1e-13 * size);
            EXPECT_LT((Vec3(L.p[1][0][k], L.p[1][1][k], L.p[1][2][k]) - pj).norm(), 1e-13 * size);
            for (int c = 0; c < 3; ++c) {
                // curvature radii: capped at 1e12 sizes on flat faces, so relative to the larger
                const double scale = std::max({std::abs(ci[c]) + std::abs(cj[c]), size});
                EXPECT_NEAR(L.hi[c][k], ci[c], 1e-11 * scale) << "lane " << k << " term " << c;
                EXPECT_NEAR(L.h[c][k], ci[c] + cj[c], 1e-11 * scale) << "lane " << k;
            }
        }
    }
}

TEST(SupportLanes, BatchedContactsAreTheOneAtATimeContactsBitForBit) {
    std::mt19937_64 rng(4);
    const Superquadric block = Superquadric::uniform(0.002, 0.0014, 0.001, 4.0);
    const Superquadric ell = Superquadric::uniform(0.002, 0.0015, 0.001, 2.0);
    const Superquadric rod{Vec3(0.002, 0.001, 0.001), 6.0, 2.0}; // two exponents: no lane
    const Superquadric* kinds[] = {&block, &ell, &rod, nullptr};
    for (int round = 0; round < 50; ++round) {
        ContactBody bi[kShapeBatch], bj[kShapeBatch];
        Vec3 guess[kShapeBatch];
        const std::size_t n = 1 + round % kShapeBatch;
        for (std::size_t k = 0; k < n; ++k) {
            const Superquadric* si = kinds[rng() % 4];
            const Superquadric* sj = si ? kinds[rng() % 4] : &block;
            bi[k] = randomBody(rng, si, Vec3::Zero());
            // from touching to apart
            bj[k] = randomBody(rng, sj, 0.0032 * randomUnit(rng));
            guess[k] = k % 2 ? Vec3::Zero() : randomUnit(rng);
        }
        ShapeContact batch[kShapeBatch];
        shapeContacts(bi, bj, guess, n, batch);
        for (std::size_t k = 0; k < n; ++k) {
            const ShapeContact one = shapeContact(bi[k], bj[k], guess[k]);
            ASSERT_EQ(one.touching, batch[k].touching);
            ASSERT_EQ(one.overlap, batch[k].overlap) << "pair " << k << " of " << n;
            ASSERT_EQ(one.normal, batch[k].normal);
            if (one.touching) {
                ASSERT_EQ(one.point, batch[k].point);
            }
            ASSERT_EQ(one.iterations, batch[k].iterations);
        }
    }
}

TEST(SupportLanes, NoLaneRaisesAFloatingPointException) {
    // demFoam runs with OpenFOAM's traps on division by zero, invalid operations and overflow:
    // the lanes compute both sides of every choice, so none may raise them, even on degenerate
    // directions (components exactly zero), spheres, or very flat and very blocky shapes
    const Superquadric shapes[] = {Superquadric::uniform(0.002, 0.0014, 0.001, 4.0),
                                   Superquadric::uniform(0.002, 0.002, 0.002, 2.0),
                                   Superquadric::uniform(0.002, 0.0002, 0.002, 10.0),
                                   Superquadric::uniform(0.002, 0.002, 1e-5, 2.5)};
    const Vec3 dirs[] = {Vec3::UnitX(),
                         Vec3::UnitY(),
                         -Vec3::UnitZ(),
                         Vec3(1, 1, 0).normalized(),
                         Vec3(1e-200, 1, 0).normalized(),
                         Vec3(0.6, 0.8, 0.0),
                         Vec3(1, 1e-160, 1e-170).normalized()};
    SupportLanes L;
    std::size_t k = 0;
    for (const Superquadric& s : shapes)
        for (const Vec3& u : dirs) {
            const ContactBody b{Vec3::Zero(), Mat3::Identity(), &s, 0.004};
            const ContactBody sphere{Vec3(0.003, 0, 0), Mat3::Identity(), nullptr, 0.001};
            for (int a = 0; a < 3; ++a)
                L.u[a][k] = u[a], L.d[a][k] = sphere.x[a];
            setLaneBody(L, 0, k, b);
            setLaneBody(L, 1, k, (k % 2) ? sphere : b);
            if (++k == SupportLanes::kLanes) {
                std::feclearexcept(FE_ALL_EXCEPT);
                evaluateSupportLanes(L, k);
                EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW));
                for (std::size_t l = 0; l < k; ++l)
                    EXPECT_TRUE(std::isfinite(L.g[l]) && std::isfinite(L.h[0][l]) &&
                                std::isfinite(L.h[2][l]));
                k = 0;
            }
        }
    if (k > 0) {
        std::feclearexcept(FE_ALL_EXCEPT);
        evaluateSupportLanes(L, k);
        EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW));
    }
}

TEST(RotationLanes, AgreeWithTheScalarRigidBodyStep) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RotationLanes L;
    Quat q0[RotationLanes::kLanes];
    Vec3 w0[RotationLanes::kLanes], I[RotationLanes::kLanes], T[RotationLanes::kLanes];
    const double dt = 2e-6, h = 0.5 * dt;
    const std::size_t n = 13; // not a whole number of vectors
    for (std::size_t k = 0; k < n; ++k) {
        q0[k] = Quat(randomRotation(rng));
        w0[k] = 300.0 * Vec3(u(rng), u(rng), u(rng));
        I[k] = 1e-10 * Vec3(1.0 + 0.5 * u(rng), 1.5 + 0.5 * u(rng), 2.0 + 0.5 * u(rng));
        T[k] = 1e-7 * Vec3(u(rng), u(rng), u(rng));
        L.set(k, q0[k], w0[k], I[k], T[k]);
    }
    kickAndTurnLanes(L, n, h, dt);
    for (std::size_t k = 0; k < n; ++k) {
        ASSERT_EQ(L.fast[k], 0.0);
        Quat q = q0[k];
        Vec3 w = w0[k];
        kickAngularMomentum(q, w, I[k], T[k], h);
        freeRotationOmega(q, w, I[k], dt);
        EXPECT_LT((L.orientation(k).coeffs() - q.coeffs()).norm(), 1e-14);
        EXPECT_LT((L.angularVelocity(k) - w).norm(), 1e-12 * w.norm());
        // the closing kick takes the new torque
        for (int a = 0; a < 3; ++a)
            L.torque[a][k] = 2.0 * T[k][a];
    }
    Vec3 before[RotationLanes::kLanes];
    for (std::size_t k = 0; k < n; ++k)
        before[k] = L.angularVelocity(k);
    kickLanes(L, n, h);
    for (std::size_t k = 0; k < n; ++k) {
        Quat q = L.orientation(k);
        Vec3 w = before[k];
        kickAngularMomentum(q, w, I[k], 2.0 * T[k], h);
        EXPECT_LT((L.angularVelocity(k) - w).norm(), 1e-12 * w.norm());
    }
}

TEST(RotationLanes, AFastTurnIsLeftToTheScalarCode) {
    RotationLanes L;
    const Vec3 I(1e-10, 2e-10, 3e-10);
    L.set(0, Quat::Identity(), Vec3(1e5, 0, 0), I, Vec3::Zero()); // 0.1 rad in 1e-6 s: fast
    L.set(1, Quat::Identity(), Vec3(10, 20, 30), I, Vec3::Zero());
    kickAndTurnLanes(L, 2, 0.5e-6, 1e-6 * 2.5);
    EXPECT_EQ(L.fast[0], 1.0);
    EXPECT_EQ(L.fast[1], 0.0);
}

TEST(RotationLanes, AFreeAsymmetricBodyKeepsEnergyAndMomentum) {
    // as RigidRotation's test of the scalar step: 1e5 steps at |omega| dt = 1e-3
    const Vec3 I(1.3e-10, 2.0e-10, 2.6e-10);
    const Vec3 w0(180.0, -150.0, 190.0);
    const double dt = 1e-3 / w0.norm();
    RotationLanes L;
    L.set(0, Quat::Identity(), w0, I, Vec3::Zero());
    const Vec3 L0 = angularMomentum(Quat::Identity(), w0, I);
    auto kinetic = [&](const Quat& q, const Vec3& w) {
        const Vec3 wb = q.conjugate() * w;
        return 0.5 * wb.dot(I.cwiseProduct(wb));
    };
    const double E0 = kinetic(Quat::Identity(), w0);
    for (int s = 0; s < 100000; ++s) {
        kickAndTurnLanes(L, 1, 0.5 * dt, dt);
        kickLanes(L, 1, 0.5 * dt);
    }
    const Quat q = L.orientation(0);
    const Vec3 w = L.angularVelocity(0);
    EXPECT_LT((angularMomentum(q, w, I) - L0).norm() / L0.norm(), 1e-6);
    EXPECT_LT(std::abs(kinetic(q, w) - E0) / E0, 1e-6);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
}

namespace {

/// Restores the automatic choice of instruction set when a test ends.
struct IsaGuard {
    ~IsaGuard() { batchIsaOverride() = BatchIsa::automatic; }
};

std::vector<BatchIsa> formsHere() {
    std::vector<BatchIsa> forms{BatchIsa::generic};
#if defined(__x86_64__) && defined(__GNUC__)
    if (__builtin_cpu_supports("avx2")) forms.push_back(BatchIsa::avx2);
    if (widestBatchIsa() == BatchIsa::avx512) forms.push_back(BatchIsa::avx512);
#endif
    return forms;
}

} // namespace

TEST(VectorLanes, EveryInstructionSetGivesTheSameBits) {
    const std::vector<BatchIsa> forms = formsHere();
    // hardware, not a missing dependency: with one form there is nothing to compare
    if (forms.size() < 2) GTEST_SKIP() << "this CPU runs only the generic form";
    IsaGuard guard;
    std::mt19937_64 rng(6);
    const Superquadric block = Superquadric::uniform(0.002, 0.0014, 0.001, 4.0);
    SupportLanes first;
    for (std::size_t k = 0; k < SupportLanes::kLanes; ++k) {
        const ContactBody a = randomBody(rng, &block, Vec3::Zero());
        const ContactBody b = randomBody(rng, k % 3 ? &block : nullptr, 0.003 * randomUnit(rng));
        const Vec3 u = randomUnit(rng);
        for (int c = 0; c < 3; ++c)
            first.u[c][k] = u[c], first.d[c][k] = b.x[c] - a.x[c];
        setLaneBody(first, 0, k, a);
        setLaneBody(first, 1, k, b);
    }
    RotationLanes turned;
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (std::size_t k = 0; k < RotationLanes::kLanes; ++k)
        turned.set(k, Quat(randomRotation(rng)), 300.0 * Vec3(uni(rng), uni(rng), uni(rng)),
                   1e-10 * Vec3(1.0, 1.5, 2.0), 1e-7 * Vec3(uni(rng), uni(rng), uni(rng)));
    std::vector<SupportLanes> supports(forms.size(), first);
    std::vector<RotationLanes> rotations(forms.size(), turned);
    for (std::size_t f = 0; f < forms.size(); ++f) {
        batchIsaOverride() = forms[f];
        evaluateSupportLanes(supports[f], SupportLanes::kLanes);
        kickAndTurnLanes(rotations[f], RotationLanes::kLanes, 1e-6, 2e-6);
        kickLanes(rotations[f], RotationLanes::kLanes, 1e-6);
    }
    for (std::size_t f = 1; f < forms.size(); ++f)
        for (std::size_t k = 0; k < SupportLanes::kLanes; ++k) {
            ASSERT_EQ(supports[f].g[k], supports[0].g[k]) << "form " << f << " lane " << k;
            for (int c = 0; c < 3; ++c) {
                ASSERT_EQ(supports[f].p[0][c][k], supports[0].p[0][c][k]);
                ASSERT_EQ(supports[f].p[1][c][k], supports[0].p[1][c][k]);
                ASSERT_EQ(supports[f].h[c][k], supports[0].h[c][k]);
                ASSERT_EQ(supports[f].hi[c][k], supports[0].hi[c][k]);
            }
            ASSERT_EQ(rotations[f].orientation(k).coeffs(), rotations[0].orientation(k).coeffs());
            ASSERT_EQ(rotations[f].angularVelocity(k), rotations[0].angularVelocity(k));
        }
}

TEST(SupportPointLanes, AgreeWithTheScalarSupportPointInEveryFormAndBatch) {
    IsaGuard guard;
    std::mt19937_64 rng(7);
    std::vector<Superquadric> shapes = oneExponentShapes(rng, 32);
    shapes.push_back(Superquadric::uniform(0.002, 0.0014, 0.001, 10.0));
    shapes.push_back(Superquadric::uniform(0.002, 0.0015, 0.001, 2.0));
    const std::vector<BatchIsa> forms = formsHere();
    for (int round = 0; round < 30; ++round) {
        const std::size_t n = 1 + round % SupportPointLanes::kLanes;
        SupportPointLanes L;
        const Superquadric* s[SupportPointLanes::kLanes];
        Mat3 R[SupportPointLanes::kLanes];
        Vec3 d[SupportPointLanes::kLanes];
        for (std::size_t k = 0; k < n; ++k) {
            s[k] = &shapes[rng() % shapes.size()];
            // some bodies unturned and along a body axis: components exactly zero
            R[k] = k % 4 == 3 ? Mat3::Identity() : randomRotation(rng);
            d[k] = k % 4 == 3 ? Vec3(-Vec3::UnitZ()) : randomUnit(rng);
            L.set(k, *s[k], R[k], d[k]);
        }
        std::vector<SupportPointLanes> byForm(forms.size(), L);
        for (std::size_t f = 0; f < forms.size(); ++f) {
            batchIsaOverride() = forms[f];
            evaluateSupportPoints(byForm[f], n);
        }
        batchIsaOverride() = BatchIsa::automatic;
        const SupportPointLanes& out = byForm[0];
        for (std::size_t k = 0; k < n; ++k) {
            const Vec3 scalar = R[k] * superquadricSupportPoint(*s[k], R[k].transpose() * d[k]);
            EXPECT_LT((out.point(k) - scalar).norm(), 1e-13 * 0.002) << "lane " << k;
            EXPECT_NEAR(out.h[k], scalar.dot(d[k]), 1e-13 * 0.002) << "lane " << k;
            for (std::size_t f = 1; f < forms.size(); ++f)
                ASSERT_EQ(byForm[f].point(k), out.point(k)) << "form " << f << " lane " << k;
            // alone, padded with copies of itself: the same bits
            SupportPointLanes one;
            one.set(0, *s[k], R[k], d[k]);
            evaluateSupportPoints(one, 1);
            ASSERT_EQ(one.point(0), out.point(k)) << "lane " << k << " of " << n;
        }
    }
}

TEST(SupportPointLanes, NoLaneRaisesAFloatingPointException) {
    // as the narrow phase's lanes: demFoam runs with OpenFOAM's traps on
    const Superquadric shapes[] = {Superquadric::uniform(0.002, 0.0002, 0.002, 10.0),
                                   Superquadric::uniform(0.002, 0.002, 1e-5, 2.5),
                                   Superquadric::uniform(0.002, 0.002, 0.002, 2.0)};
    const Vec3 dirs[] = {Vec3::UnitX(), -Vec3::UnitZ(), Vec3(1e-200, 1, 0).normalized(),
                         Vec3(1, 1e-160, 1e-170).normalized(), Vec3(0.6, 0.8, 0.0)};
    SupportPointLanes L;
    std::size_t k = 0;
    for (const Superquadric& s : shapes)
        for (const Vec3& d : dirs)
            L.set(k++, s, Mat3::Identity(), d);
    std::feclearexcept(FE_ALL_EXCEPT);
    evaluateSupportPoints(L, k);
    EXPECT_FALSE(std::fetestexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW));
    for (std::size_t l = 0; l < k; ++l)
        EXPECT_TRUE(std::isfinite(L.h[l]) && L.point(l).allFinite()) << "lane " << l;
}

TEST(FlatTouchBatch, BatchedTouchesAreTheOneAtATimeTouchesBitForBit) {
    // a box corner with blocks, ellipsoids, two-exponent rods (no lanes) and spheres pressed
    // into its faces: the touches found a batch at a time are those of touchesOf, bit for bit
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const Superquadric kinds[] = {Superquadric::uniform(0.002, 0.0014, 0.001, 4.0),
                                  Superquadric::uniform(0.002, 0.0015, 0.001, 2.0),
                                  Superquadric{Vec3(0.002, 0.001, 0.001), 6.0, 2.0}};
    ParticleStore p;
    for (int k = 0; k < 60; ++k) {
        // within 3 mm of the low corner of the box: touching one, two or three faces, or none
        const Vec3 x(0.0005 + 0.003 * u01(rng), 0.0005 + 0.003 * u01(rng),
                     0.0005 + 0.003 * u01(rng));
        if (k % 5 == 4)
            p.addSphere(static_cast<ParticleId>(k), 0, 0.0015, 2500.0, x);
        else
            p.addSuperquadric(static_cast<ParticleId>(k), 0, kinds[k % 3], 2500.0, x,
                              Quat(randomRotation(rng)));
    }
    const BoxWall box("box", 0, Vec3::Zero(), Vec3(0.1, 0.1, 0.1));
    FlatTouchBatch batch;
    std::size_t touches = 0, checked = 0;
    auto check = [&] {
        batch.evaluate(p);
        for (std::size_t q = 0; q < batch.items(); ++q) {
            WallTouch alone[Wall::kMaxTouches];
            const int n = box.touchesOf(p, batch.tag(q), alone, 0.0);
            ASSERT_EQ(n, batch.count(q)) << "particle " << batch.tag(q);
            for (int t = 0; t < n; ++t) {
                const WallTouch& b = batch.touches(q)[t];
                ASSERT_EQ(b.element, alone[t].element);
                ASSERT_EQ(b.overlap, alone[t].overlap);
                ASSERT_EQ(b.point, alone[t].point);
                ASSERT_EQ(b.normal, alone[t].normal);
                EXPECT_GT(b.overlap, 0.0);
            }
            touches += static_cast<std::size_t>(n);
            ++checked;
        }
        batch.clear();
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        FlatFace faces[Wall::kMaxTouches];
        const int nf = box.flatFacesOf(p, i, faces, 0.0);
        ASSERT_GE(nf, 0);
        if (nf == 0) continue;
        if (!batch.fits(nf)) check();
        batch.add(p, i, faces, nf, static_cast<std::uint32_t>(i));
    }
    check();
    EXPECT_GT(checked, 30u);
    EXPECT_GT(touches, checked); // corners: several faces per particle
}
