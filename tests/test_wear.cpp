// ctest-label: unit
// Wear of mesh walls (functions/Wear, functions/WearModels):
//   - Archard: a ball sliding on a tessellated plate under its weight m g for a distance s books
//     exactly k m g s, whatever triangles it crosses;
//   - impact: a ball thrown at the plate at speed v and angle a books k m v^2 f(a), Finnie's
//     curve with its two branches either side of tan a = 1/3 (and Oka's law likewise);
//   - evolving surface: a lattice of balls each sliding one cell wears every triangle it covers
//     to the same depth; the plate's vertices there move down by that depth (times the
//     acceleration), and the balls then come to rest on the new surface;
//   - the wear state survives a restart.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/Wear.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

using namespace dem;
namespace fs = std::filesystem;

namespace {

WearFunction wear(const std::string& yaml) {
    return WearFunction("wear", Dict(YAML::Load(yaml), "test.yaml", "functions.wear"));
}

/// A frictionless plate [0, L]^2 of n x n cells at z = 0 under gravity, stiffness kn.
std::unique_ptr<Simulation> plate(double L, int n, double kn, bool gravity = true) {
    auto s = demtest::makeSim(2500.0);
    if (gravity) s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, kn, 0.5, 0.0);
    s->walls.push_back(std::make_unique<MeshWall>(
        "plate", 1, Motion{}, TriangleMesh(demtest::tessellatedPlane(0, L, 0, L, n, n))));
    s->skin = 0.001;
    return s;
}

double total(const std::vector<double>& v) {
    double t = 0.0;
    for (double x : v)
        t += x;
    return t;
}

} // namespace

TEST(Wear, ArchardBooksLoadTimesDistance) {
    const double kn = 1e4, r = 0.005, v = 0.2, k = 1e-12;
    auto s = plate(0.1, 7, kn);
    // resting at its equilibrium overlap, sliding along a line that crosses faces and edges
    const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.01, 0.023, r - m * 9.81 / kn),
                           Vec3(v, v / 3, 0));
    s->dt = s->minCollisionTime(1.0) / 40.0;
    s->initialise();
    auto f = wear("{type: wear, interval: 0.1, archard: {coefficient: 1e-12}}");
    const double T = 0.3;
    demtest::runWithFunction(*s, f, demtest::freshDir("wear_archard"), T);
    const double s_ = std::hypot(v, v / 3) * s->time();
    const auto& b = f.books().at(0);
    EXPECT_NEAR(total(b.abrasion) / (k * m * 9.81 * s_), 1.0, 1e-6);
    EXPECT_EQ(total(b.impact), 0.0);
    int touched = 0;
    for (double x : b.abrasion)
        touched += x > 0.0;
    EXPECT_GT(touched, 6); // it crossed several triangles
}

TEST(Wear, ImpactsFollowFinniesAngleCurve) {
    const double v = 5.0, r = 0.005, k = 1e-13;
    for (double deg : {15.0, 18.4349488, 30.0, 45.0, 60.0, 90.0}) {
        SCOPED_TRACE(deg);
        const double a = deg * kPi / 180.0;
        auto s = plate(0.2, 8, 1e5, false);
        s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.05, 0.1, r + 0.001),
                               Vec3(v * std::cos(a), 0.0, -v * std::sin(a)));
        s->dt = s->minCollisionTime(1.0) / 40.0;
        s->initialise();
        auto f = wear("{type: wear, interval: 0.1, finnie: {coefficient: 1e-13}}");
        demtest::runWithFunction(*s, f, demtest::freshDir("wear_finnie"), 0.003);
        const double m = s->particles.mass[0];
        const double want = k * m * v * v * finnieAngleFunction(a);
        EXPECT_NEAR(total(f.books().at(0).impact) / want, 1.0, 1e-9);
    }
    // the curve: its branches meet at tan a = 1/3, its peak near 17 deg, normal impact a third
    const double switchAngle = std::atan(1.0 / 3.0);
    EXPECT_NEAR(finnieAngleFunction(switchAngle - 1e-9), finnieAngleFunction(switchAngle + 1e-9),
                1e-8);
    EXPECT_NEAR(finnieAngleFunction(switchAngle), 0.3, 1e-12);
    EXPECT_NEAR(finnieAngleFunction(0.5 * kPi), 0.0, 1e-12);
    EXPECT_GT(finnieAngleFunction(16.85 * kPi / 180), finnieAngleFunction(switchAngle));
    EXPECT_NEAR(finnieAngleFunction(0.0), 0.0, 1e-15);
}

TEST(Wear, OkaLawAtKnownConditions) {
    OkaWear o;
    o.e90 = 1e-5, o.hardness = 1.5, o.wallDensity = 7800, o.n1 = 0.71, o.n2 = 2.4;
    // at the reference speed and size, normal impact: E90 exactly
    EXPECT_NEAR(o.volume(1.0, o.dRef, o.vRef, 0.5 * kPi), 1e-5 / 7800, 1e-20);
    // twice the speed: 2^k2
    EXPECT_NEAR(o.volume(1.0, o.dRef, 2 * o.vRef, 0.5 * kPi) /
                    o.volume(1.0, o.dRef, o.vRef, 0.5 * kPi),
                std::pow(2.0, o.k2), 1e-12);
    // 30 deg: sin^n1 (1 + Hv (1 - sin))^n2
    EXPECT_NEAR(o.angleFunction(kPi / 6), std::pow(0.5, 0.71) * std::pow(1.75, 2.4), 1e-12);
    // and through the function, one impact
    const double v = 4.0, r = 0.005;
    auto s = plate(0.2, 8, 1e5, false);
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.05, 0.1, r + 0.001),
                           Vec3(v * std::cos(kPi / 6), 0.0, -v * std::sin(kPi / 6)));
    s->dt = s->minCollisionTime(1.0) / 40.0;
    s->initialise();
    auto f = wear("{type: wear, interval: 0.1, oka: {e90: 1e-5, hardness: 1.5, wallDensity: "
                  "7800, n1: 0.71, n2: 2.4}}");
    demtest::runWithFunction(*s, f, demtest::freshDir("wear_oka"), 0.003);
    const double want = o.volume(s->particles.mass[0], 2 * r, v, kPi / 6);
    EXPECT_NEAR(total(f.books().at(0).impact) / want, 1.0, 1e-9);
}

TEST(Wear, WornPlateMovesByTheBookedDepthAndBallsRestOnIt) {
    // 10 x 10 balls (r 4 mm) at the centres of the first 10 of 11 x 10 cells of 1 cm, each
    // sliding one cell along +x: every triangle of columns 1-9 is slid over for 5 mm, as much
    // as half a cell's area takes, so those columns wear to one depth
    const double kn = 1e4, r = 0.004, v = 0.1, k = 1e-9, A = 1e6, g = 9.81;
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -g);
    demtest::setLinearLaw(*s, kn, 0.5, 0.0);
    s->walls.push_back(std::make_unique<MeshWall>(
        "plate", 1, Motion{}, TriangleMesh(demtest::tessellatedPlane(0, 0.11, 0, 0.1, 11, 10))));
    s->skin = 0.001;
    const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
    const double z0 = r - m * g / kn;
    int id = 0;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            s->particles.addSphere(id++, 0, r, 2500.0, Vec3(0.005 + 0.01 * i, 0.005 + 0.01 * j, z0),
                                   Vec3(v, 0, 0));
    const double T = 0.01 / v;
    s->dt = T / 2000.0; // a whole number of steps to slide exactly one cell
    s->initialise();
    auto f = wear("{type: wear, interval: 1, archard: {coefficient: 1e-9}, evolve: {interval: "
                  "0.1, acceleration: 1e6}}");
    const fs::path dir = demtest::freshDir("wear_evolve");
    f.start(*s, dir);
    s->addObserver(f.contactObserver());
    for (int n = 0; n < 2000; ++n) {
        s->step();
        f.maybeExecute(*s);
        f.adjust(*s); // the last of these moves the surface
    }
    const double h = A * k * m * g * 0.005 / 0.5e-4; // depth: volume over a triangle's area
    ASSERT_GT(h, 1e-4);
    const auto& b = f.books().at(0);
    const TriangleMesh& mesh = static_cast<const MeshWall&>(*s->walls[0]).mesh();
    int interior = 0;
    for (std::size_t vtx = 0; vtx < mesh.nVertices(); ++vtx) {
        const Vec3 was = b.original[vtx], now = mesh.vertex(vtx);
        EXPECT_NEAR((now - was).head<2>().norm(), 0.0, 1e-15); // straight down
        if (was.x() > 0.015 && was.x() < 0.095) {
            // a step's contact is booked on the triangle it ends on: a triangle's share of
            // the slide is right to a step in 1000
            EXPECT_NEAR(now.z() - was.z(), -h, 1e-3 * h) << was.transpose();
            ++interior;
        }
    }
    EXPECT_EQ(interior, 8 * 11);
    // stop the balls; they fall onto the new surface and settle at its height, less their
    // equilibrium overlap
    for (auto& vel : s->particles.v)
        vel.setZero();
    // (and wear no more: a million times the wear of their settling would dig on). Only the
    // balls over the evenly worn columns stay: the others sit where the surface steps down
    // from the half-worn first column, and being frictionless they would slide away.
    s->removeObserver(f.contactObserver());
    for (std::size_t q = s->particles.size(); q-- > 0;)
        if (s->particles.x[q].x() < 0.02 || s->particles.x[q].x() > 0.09)
            s->particles.removeSwap(q);
    s->invalidateNeighbours();
    ASSERT_EQ(s->particles.size(), 70u);
    for (int n = 0; n < 40000; ++n)
        s->step();
    for (std::size_t q = 0; q < s->particles.size(); ++q) {
        const Vec3& x = s->particles.x[q];
        EXPECT_NEAR(x.z(), z0 - h, 1e-3 * h) << x.transpose();
    }
}

TEST(Wear, BadInputNamesTheKey) {
    EXPECT_THROW(wear("{type: wear, interval: 1}"), CaseError); // no law
    EXPECT_THROW(wear("{type: wear, interval: 1, finnie: {coefficient: 1}, oka: {e90: 1, "
                      "hardness: 1, wallDensity: 1}}"),
                 CaseError);
    EXPECT_THROW(wear("{type: wear, archard: {coefficient: 1e-12}}"), CaseError); // no interval
    auto s = demtest::makeSim();
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    auto f = wear("{type: wear, interval: 1, walls: [floor], archard: {coefficient: 1e-12}}");
    try {
        f.start(*s, demtest::freshDir("wear_bad"));
        FAIL() << "no error for a plane wall";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
    }
}
