// ctest-label: unit
// The heap measurement (angle of repose, packing) on heaps of known slope and packing, and
// superquadric creation from the case file: masses from the shapes' volumes (closed form from the
// half axes and exponents), volume-equivalent sizes, drawn exponents and aspect ratios inside
// their ranges, random and fixed orientations.
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"
#include "functions/HeapAngle.hpp"
#include "case/Case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace dem;

namespace {

/// A symmetric pile of spheres (diameter d) stacked in columns whose heights follow a triangle
/// of the given slope, on a floor at z = 0.
std::vector<HeapGrain> triangularPile(double slopeDeg, double d, double halfWidth) {
    std::vector<HeapGrain> g;
    const double t = std::tan(slopeDeg * kPi / 180.0);
    const double v = kPi / 6.0 * d * d * d;
    for (double x = -halfWidth; x <= halfWidth + 1e-12; x += d) {
        const double H = t * (halfWidth - std::abs(x));
        for (double z = 0.5 * d; z + 0.5 * d <= H + 0.5 * d; z += d)
            g.push_back({x, z - 0.5 * d, z + 0.5 * d, z, v});
    }
    return g;
}

} // namespace

TEST(HeapAngle, MeasuresTheSlopeOfKnownPiles) {
    for (double slope : {15.0, 25.0, 35.0, 45.0}) {
        const double d = 0.001;
        const auto pile = triangularPile(slope, d, 0.1);
        HeapSettings s;
        s.binWidth = 2 * d;
        const HeapProfile h = measureHeap(pile, s, d);
        // columns quantise heights to d: the fitted slope is within a degree of the triangle's
        EXPECT_NEAR(h.angle, slope, 1.0) << "slope " << slope;
        EXPECT_NEAR(h.angleLeft, h.angleRight, 1.0);
        EXPECT_GT(h.binsLeft, 5);
        EXPECT_NEAR(h.height, std::tan(slope * kPi / 180) * 0.1, 2 * d);
    }
}

TEST(HeapAngle, PackingOfASimpleCubicBlockIsPiOverSix) {
    // a block of spheres on a cubic lattice, 3 deep: bins hold whole columns, tops are flat
    const double d = 0.002;
    std::vector<HeapGrain> g;
    for (int i = 0; i < 20; ++i)
        for (int k = 0; k < 10; ++k)
            for (int j = 0; j < 3; ++j)
                g.push_back(
                    {(i + 0.5) * d, k * d, (k + 1) * d, (k + 0.5) * d, kPi / 6 * d * d * d});
    HeapSettings s;
    s.binWidth = d;
    const HeapProfile h = measureHeap(g, s, 3 * d);
    EXPECT_NEAR(h.packing, kPi / 6, 1e-9);
    EXPECT_NEAR(h.height, 10 * d, 1e-12);
    EXPECT_LT(h.angle, 1e-6); // flat top
}

TEST(HeapAngle, GrainsOfTheStoreUseTheirTrueExtent) {
    ParticleStore p;
    const Superquadric flat = Superquadric::uniform(0.004, 0.003, 0.001, 6.0);
    // lying flat: reaches c = 1 mm up; stood on its end by a quarter turn about y: a = 4 mm
    p.addSuperquadric(0, 0, flat, 2500.0, Vec3(0, 0, 0.01), Quat::Identity());
    p.addSuperquadric(1, 0, flat, 2500.0, Vec3(0.02, 0, 0.01),
                      Quat(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitY())));
    p.addSphere(2, 0, 0.002, 2500.0, Vec3(0.04, 0, 0.01));
    double depth = 0;
    const auto g = heapGrains(p, 0, &depth);
    EXPECT_NEAR(g[0].top - 0.01, 0.001, 1e-12);
    EXPECT_NEAR(g[1].top - 0.01, 0.004, 1e-12);
    EXPECT_NEAR(g[2].top - 0.01, 0.002, 1e-15);
    EXPECT_NEAR(g[0].volume, superquadricVolume(flat), 1e-18);
    EXPECT_NEAR(depth, 2 * 0.003, 1e-12); // the widest across y: the first grain's b
}

namespace {

/// The volume of (|x/a|^n2 + |y/b|^n2)^(n1/n2) + |z/c|^n1 <= 1 from its half axes and exponents
/// alone, not through the code's shape functions. Sliced across z: the slice at z is the
/// superellipse |x/a|^n2 + |y/b|^n2 <= rho^n2, rho = (1 - |z/c|^n1)^(1/n1), of area
/// 4 a b rho^2 G(1 + 1/n2)^2 / G(1 + 2/n2); and the integral of rho^2 over z in [-c, c] is
/// 2 c G(1 + 1/n1) G(1 + 2/n1) / G(1 + 3/n1) (G: Gamma). One exponent m: 8abc G(1+1/m)^3/G(1+3/m).
double slicedVolume(double a, double b, double c, double n1, double n2) {
    const auto G = [](double x) { return std::tgamma(x); };
    return 8.0 * a * b * c * G(1 + 1 / n2) * G(1 + 1 / n2) / G(1 + 2 / n2) * G(1 + 1 / n1) *
           G(1 + 2 / n1) / G(1 + 3 / n1);
}

double slicedVolume(const Superquadric& s) {
    return slicedVolume(s.halfAxes.x(), s.halfAxes.y(), s.halfAxes.z(), s.n1, s.n2);
}

/// Jaklic, Leonardis and Solina (2000), eq. 2.60: V = 2abc e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2),
/// e1 = 2/n1, e2 = 2/n2, with B from Gamma.
double jaklicVolume(double a, double b, double c, double n1, double n2) {
    const auto B = [](double x, double y) {
        return std::tgamma(x) * std::tgamma(y) / std::tgamma(x + y);
    };
    const double e1 = 2 / n1, e2 = 2 / n2;
    return 2.0 * a * b * c * e1 * e2 * B(0.5 * e1 + 1, e1) * B(0.5 * e2, 0.5 * e2);
}

} // namespace

TEST(ShapeCreation, ReferenceVolumeHasTheKnownLimits) {
    const double a = 0.003, b = 0.002, c = 0.0015;
    // exponent 2: the ellipsoid
    EXPECT_NEAR(slicedVolume(a, b, c, 2, 2) / (4.0 / 3.0 * kPi * a * b * c), 1.0, 1e-14);
    // large exponents: the box 2a x 2b x 2c; n1 large, n2 = 2: the elliptic cylinder of height
    // 2c; n1 = 2, n2 large: square slices shrinking as an ellipse, 16/3 abc (all to O(1/n))
    const double big = 1e5;
    EXPECT_NEAR(slicedVolume(a, b, c, big, big) / (8 * a * b * c), 1.0, 1e-4);
    EXPECT_NEAR(slicedVolume(a, b, c, big, 2) / (2 * kPi * a * b * c), 1.0, 1e-4);
    EXPECT_NEAR(slicedVolume(a, b, c, 2, big) / (16.0 / 3.0 * a * b * c), 1.0, 1e-4);
    EXPECT_LT(slicedVolume(a, b, c, 50, 50), 8 * a * b * c);
    // the slicing and the beta-function form agree, with n1 the exponent along z
    for (const double n1 : {2.0, 3.0, 4.5, 8.0, 20.0})
        for (const double n2 : {2.0, 2.5, 6.0, 12.0})
            EXPECT_NEAR(jaklicVolume(a, b, c, n1, n2) / slicedVolume(a, b, c, n1, n2), 1.0, 1e-13)
                << "n1 " << n1 << " n2 " << n2;
}

namespace {

/// A case directory whose particles block has the given shape lines.
std::filesystem::path shapeCase(const std::string& name, const std::string& shape) {
    const auto dir = demtest::freshDir(name);
    std::ofstream(dir / "dem.yaml") << R"(time: {endTime: 0.01, stepsPerCollision: 20}
gravity: [0, 0, -9.81]
materials:
  rock: {density: 2700}
  steel: {density: 7800}
particles:
  - material: rock
    fill:
      region: {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
      diameter: {distribution: uniform, min: 0.004, max: 0.006}
      count: 400
      seed: 4
      shape: )" << shape << R"(
walls:
  - {name: box, type: box, material: steel, min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
interactions:
  - {between: [rock, rock], model: linearSpringDashpot, stiffness: 2.0e4, restitution: 0.5, friction: 0.5}
  - {between: [rock, steel], model: linearSpringDashpot, stiffness: 2.0e4, restitution: 0.5, friction: 0.5}
)";
    return dir;
}

} // namespace

TEST(ShapeCreation, DrawsShapesFromTheirDistributions) {
    const auto c = loadCase(shapeCase(
        "shapes_drawn", "{type: superquadric, exponent: {distribution: uniform, min: 3, max: 8}, "
                        "aspectRatioB: {distribution: uniform, min: 0.5, max: 0.9}, "
                        "aspectRatioC: 0.6}"));
    const ParticleStore& p = c->sim.particles;
    ASSERT_EQ(p.size(), 400u);
    double mMin = 1e9, mMax = 0, bMin = 1e9, bMax = 0, dMin = 1e9, dMax = 0;
    Vec3 meanAxis = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_FALSE(p.isSphere(i));
        const ShapeEntry& e = p.shapes[static_cast<std::size_t>(p.shape[i])];
        const Superquadric& s = e.geometry;
        EXPECT_EQ(s.n1, s.n2);
        mMin = std::min(mMin, s.n1), mMax = std::max(mMax, s.n1);
        const double b = s.halfAxes.y() / s.halfAxes.x();
        bMin = std::min(bMin, b), bMax = std::max(bMax, b);
        EXPECT_NEAR(s.halfAxes.z() / s.halfAxes.x(), 0.6, 1e-12);
        // the mass is the density times the shape's volume, and the drawn diameter is that
        // volume's equivalent sphere's (volume from the half axes and exponent, not the code's)
        const double V = slicedVolume(s);
        EXPECT_NEAR(p.mass[i], 2700.0 * V, 1e-12 * p.mass[i]);
        const double d = std::cbrt(6.0 * V / kPi);
        EXPECT_GE(d, 0.004 * (1 - 1e-12));
        EXPECT_LE(d, 0.006 * (1 + 1e-12));
        EXPECT_NEAR(e.properties.equivalentDiameter, d, 1e-12 * d);
        dMin = std::min(dMin, d), dMax = std::max(dMax, d);
        meanAxis += p.q[i] * Vec3::UnitX();
        // inside the region by its bounding sphere
        EXPECT_GE(p.x[i].minCoeff(), p.radius[i] - 1e-12);
        EXPECT_LE(p.x[i].maxCoeff(), 0.1 - p.radius[i] + 1e-12);
    }
    EXPECT_GE(mMin, 3.0);
    EXPECT_LE(mMax, 8.0);
    EXPECT_GT(mMax - mMin, 4.0);    // really drawn, not fixed
    EXPECT_GT(dMax - dMin, 0.0015); // sizes too, over most of [4, 6] mm
    EXPECT_GE(bMin, 0.5 - 1e-12);
    EXPECT_LE(bMax, 0.9 + 1e-12);
    // uniformly random orientations: the body x axes average to ~0 (sd of the mean 1/sqrt(3N))
    EXPECT_LT((meanAxis / 400.0).norm(), 5.0 / std::sqrt(3.0 * 400.0));
}

TEST(ShapeCreation, FixedOrientationAndTwoExponents) {
    const auto c = loadCase(shapeCase("shapes_fixed",
                                      "{type: superquadric, exponentAxial: 8, exponentRadial: 2, "
                                      "aspectRatioB: 1, aspectRatioC: 1.5, "
                                      "orientation: {axis: [1, 0, 0], angle: 90}}"));
    const ParticleStore& p = c->sim.particles;
    const Quat q(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitX()));
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Superquadric& s = p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
        EXPECT_EQ(s.n1, 8.0);
        EXPECT_EQ(s.n2, 2.0);
        EXPECT_LT(p.q[i].angularDistance(q), 1e-12);
        // b/a = 1, c/a = 1.5; the two-exponent volume, as sliced
        EXPECT_NEAR(s.halfAxes.y() / s.halfAxes.x(), 1.0, 1e-12);
        EXPECT_NEAR(s.halfAxes.z() / s.halfAxes.x(), 1.5, 1e-12);
        const double V = slicedVolume(s);
        EXPECT_NEAR(p.mass[i], 2700.0 * V, 1e-12 * p.mass[i]);
        const double d = std::cbrt(6.0 * V / kPi);
        EXPECT_GE(d, 0.004 * (1 - 1e-12));
        EXPECT_LE(d, 0.006 * (1 + 1e-12));
    }
}

TEST(ShapeCreation, ExponentsMayBeDrawnOverTheWholeAcceptedRange) {
    // a drawn exponent is not a size: the neighbour search's 20:1 size limit does not apply
    const auto c = loadCase(shapeCase(
        "shapes_wide", "{type: superquadric, exponent: {distribution: uniform, min: 2, max: 50}}"));
    double mMax = 0;
    for (const ShapeEntry& e : c->sim.particles.shapes)
        mMax = std::max(mMax, e.geometry.n1);
    EXPECT_GT(mMax, 40.0);
    EXPECT_LE(mMax, 50.0);
}
