// ctest-label: unit
// Superquadric mass properties: exact in the sphere and ellipsoid limits, and equal to a direct
// numerical integration for blocky and cylinder-like shapes; bounding radius against a
// brute-force search of the surface.
#include "shapes/Superquadric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace dem;

namespace dem {
// readable test parameters in gtest's output
void PrintTo(const Superquadric& s, std::ostream* os) {
    *os << "superquadric " << s.halfAxes.transpose() << " n " << s.n1 << ", " << s.n2;
}
} // namespace dem

TEST(BetaFunction, KnownValues) {
    EXPECT_NEAR(betaFunction(0.5, 0.5), kPi, 1e-13);
    EXPECT_NEAR(betaFunction(1.0, 1.0), 1.0, 1e-14);
    EXPECT_NEAR(betaFunction(2.0, 3.0), 1.0 / 12.0, 1e-15);
    EXPECT_NEAR(betaFunction(1.5, 1.0), 2.0 / 3.0, 1e-14);
}

TEST(SuperquadricShape, SphereLimitIsExact) {
    const double R = 0.003;
    const ShapeProperties p = shapeProperties(Superquadric::uniform(R, R, R, 2.0));
    const double V = 4.0 / 3.0 * kPi * R * R * R;
    EXPECT_NEAR(p.volume / V, 1.0, 1e-13);
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(p.principalInertia[k] / (0.4 * V * R * R), 1.0, 1e-13);
    EXPECT_NEAR(p.equivalentDiameter / (2 * R), 1.0, 1e-13);
    EXPECT_NEAR(p.boundingRadius / R, 1.0, 1e-8);
    EXPECT_GE(p.boundingRadius, R);
}

TEST(SuperquadricShape, EllipsoidLimitIsExact) {
    const double a = 0.004, b = 0.0025, c = 0.0015;
    const ShapeProperties p = shapeProperties(Superquadric::uniform(a, b, c, 2.0));
    const double V = 4.0 / 3.0 * kPi * a * b * c;
    EXPECT_NEAR(p.volume / V, 1.0, 1e-13);
    EXPECT_NEAR(p.principalInertia.x() / (V * (b * b + c * c) / 5), 1.0, 1e-13);
    EXPECT_NEAR(p.principalInertia.y() / (V * (a * a + c * c) / 5), 1.0, 1e-13);
    EXPECT_NEAR(p.principalInertia.z() / (V * (a * a + b * b) / 5), 1.0, 1e-13);
    EXPECT_NEAR(p.boundingRadius / a, 1.0, 1e-8);
}

namespace {

/// Volume and second moments by integrating over x, y the exact z extent of the shape
/// (midpoint rule on the quarter plane; the integrand vanishes like a root at the rim).
struct Moments {
    double volume, xx, yy, zz;
};
Moments integrate(const Superquadric& s, int n) {
    const double a = s.halfAxes.x(), b = s.halfAxes.y(), c = s.halfAxes.z();
    Moments m{0, 0, 0, 0};
    const double hx = a / n, hy = b / n;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = (i + 0.5) * hx, y = (j + 0.5) * hy;
            const double xy = std::pow(x / a, s.n2) + std::pow(y / b, s.n2);
            if (xy >= 1.0) continue;
            const double zMax = c * std::pow(1.0 - std::pow(xy, s.n1 / s.n2), 1.0 / s.n1);
            const double dA = 4.0 * hx * hy; // four quadrants
            m.volume += 2.0 * zMax * dA;
            m.xx += x * x * 2.0 * zMax * dA;
            m.yy += y * y * 2.0 * zMax * dA;
            m.zz += 2.0 / 3.0 * zMax * zMax * zMax * dA;
        }
    return m;
}

} // namespace

class BlockyShape : public ::testing::TestWithParam<Superquadric> {};

TEST_P(BlockyShape, MatchesNumericalIntegration) {
    const Superquadric s = GetParam();
    ASSERT_EQ(s.problem(), "");
    const ShapeProperties p = shapeProperties(s);
    const Moments m = integrate(s, 1500);
    // midpoint rule with a root-type rim: a few 1e-6 relative at this resolution (measured)
    EXPECT_NEAR(p.volume / m.volume, 1.0, 1e-4);
    EXPECT_NEAR(p.principalInertia.x() / (m.yy + m.zz), 1.0, 1e-4);
    EXPECT_NEAR(p.principalInertia.y() / (m.xx + m.zz), 1.0, 1e-4);
    EXPECT_NEAR(p.principalInertia.z() / (m.xx + m.yy), 1.0, 1e-4);
    EXPECT_NEAR(p.equivalentDiameter, std::cbrt(6.0 * m.volume / kPi), 1e-4 * p.equivalentDiameter);
}

TEST_P(BlockyShape, BoundingRadiusHoldsTheWholeSurface) {
    const Superquadric s = GetParam();
    const ShapeProperties p = shapeProperties(s);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> eta(-0.5 * kPi, 0.5 * kPi), om(-kPi, kPi);
    double rMax = 0.0;
    for (int k = 0; k < 200000; ++k) {
        const Vec3 x = s.surfacePoint(eta(rng), om(rng));
        EXPECT_NEAR(s.insideFunction(x), 1.0, 1e-9);
        rMax = std::max(rMax, x.norm());
        if (::testing::Test::HasFailure()) break;
    }
    EXPECT_LE(rMax, p.boundingRadius);
    EXPECT_GT(rMax, p.boundingRadius * (1.0 - 1e-3)); // the random search gets close to it
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, BlockyShape,
    ::testing::Values(Superquadric::uniform(0.004, 0.003, 0.002, 4.0),
                      Superquadric::uniform(0.003, 0.003, 0.0045, 8.0),
                      Superquadric::uniform(0.002, 0.002, 0.002, 10.0),
                      Superquadric{Vec3(0.002, 0.002, 0.004), 10.0, 2.0}, // a rounded cylinder
                      Superquadric{Vec3(0.003, 0.0015, 0.002), 3.0, 6.0}),
    [](const ::testing::TestParamInfo<Superquadric>& info) {
        const Superquadric& q = info.param;
        auto mm = [](double v) { return std::to_string(static_cast<int>(std::lround(v * 1e4))); };
        return "n" + std::to_string(static_cast<int>(q.n1)) + "_" +
               std::to_string(static_cast<int>(q.n2)) + "_axes" + mm(q.halfAxes.x()) + "x" +
               mm(q.halfAxes.y()) + "x" + mm(q.halfAxes.z());
    });

TEST(SuperquadricShape, BlockierShapesFillMoreOfTheirBox) {
    double last = 0.0;
    for (const double m : {2.0, 3.0, 4.0, 8.0, 16.0, 50.0}) {
        const double f = shapeProperties(Superquadric::uniform(1, 1, 1, m)).volume / 8.0;
        EXPECT_GT(f, last) << "m = " << m;
        last = f;
    }
    // |x|^m + |y|^m + |z|^m <= 1 has volume 8 Gamma(1 + 1/m)^3 / Gamma(1 + 3/m)
    const double m = 50.0;
    const double exact = std::pow(std::tgamma(1 + 1 / m), 3) / std::tgamma(1 + 3 / m);
    EXPECT_NEAR(last, exact, 1e-12);
}

TEST(SuperquadricShape, RefusesConcaveAndDegenerateShapes) {
    EXPECT_NE(Superquadric::uniform(1, 1, 1, 1.5).problem().find("at least 2"), std::string::npos);
    EXPECT_NE(Superquadric::uniform(1, 0, 1, 2).problem().find("positive"), std::string::npos);
    EXPECT_NE(Superquadric::uniform(1, 1, 1, 80).problem().find("above 50"), std::string::npos);
    EXPECT_EQ(Superquadric::uniform(1, 2, 3, 2).problem(), "");
}

TEST_P(BlockyShape, SupportPointIsTheFarthestPointAlongTheDirection) {
    const Superquadric s = GetParam();
    std::mt19937_64 rng(6);
    std::normal_distribution<double> nd(0, 1);
    std::uniform_real_distribution<double> eta(-0.5 * kPi, 0.5 * kPi), om(-kPi, kPi);
    std::vector<Vec3> samples(100000);
    for (auto& x : samples)
        x = s.surfacePoint(eta(rng), om(rng));
    const double size = s.halfAxes.maxCoeff();
    for (int k = 0; k < 200; ++k) {
        Vec3 d(nd(rng), nd(rng), nd(rng));
        if (k < 6) d = Vec3::Zero(), d[k % 3] = k < 3 ? 1.0 : -1.0; // the axes themselves
        const Vec3 p = s.support(d);
        ASSERT_NEAR(s.insideFunction(p), 1.0, 1e-9) << "support point off the surface";
        double best = -1e300;
        for (const Vec3& x : samples)
            best = std::max(best, x.dot(d));
        // no surface sample beats it; the sampled maximum comes close (sampling density)
        EXPECT_GE(p.dot(d), best - 1e-12 * size * d.norm());
        EXPECT_LT(p.dot(d) - best, 2e-2 * size * d.norm());
    }
}

TEST(SuperquadricShape, SupportOfAnEllipsoidIsClosedForm) {
    const Superquadric s = Superquadric::uniform(0.004, 0.002, 0.001, 2.0);
    const Vec3 d(0.3, -0.8, 0.5);
    const Vec3 a2 = s.halfAxes.cwiseProduct(s.halfAxes);
    const Vec3 exact = a2.cwiseProduct(d) / std::sqrt(d.dot(a2.cwiseProduct(d)));
    EXPECT_NEAR((s.support(d) - exact).norm(), 0.0, 1e-15);
}

TEST(SuperquadricShape, ScaledPropertiesEqualThoseOfTheScaledShape) {
    const Superquadric unit{Vec3(1.0, 0.6, 0.45), 7.0, 3.0};
    const double f = 0.0021;
    const ShapeProperties a = scaledProperties(shapeProperties(unit), f);
    const ShapeProperties b = shapeProperties({f * unit.halfAxes, unit.n1, unit.n2});
    EXPECT_NEAR(a.volume / b.volume, 1.0, 1e-12);
    EXPECT_LT((a.principalInertia - b.principalInertia).norm(), 1e-12 * b.principalInertia.norm());
    EXPECT_NEAR(a.boundingRadius / b.boundingRadius, 1.0, 1e-12);
    EXPECT_NEAR(a.equivalentDiameter / b.equivalentDiameter, 1.0, 1e-12);
    EXPECT_NEAR(a.turningCompliance / b.turningCompliance, 1.0, 1e-9);
    EXPECT_GT(b.turningCompliance, 0.0);
}
