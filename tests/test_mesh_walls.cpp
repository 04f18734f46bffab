// ctest-label: unit
// Triangle-mesh walls: STL files round trip and bad ones are refused by name; the mesh check
// names its problem triangles; the contact search gives one contact per touch of a face, edge or
// vertex; a sphere on a finely tessellated incline rolls and slides as theory says, with the
// same force as on an analytic plane at every step, across every edge; a generated mill has the
// dimensions asked for; a ball in a mill centrifuges above critical speed and not below.
#include "TestSupport.hpp"
#include "core/Error.hpp"
#include "geometry/ChuteGeometry.hpp"
#include "geometry/HopperGeometry.hpp"
#include "geometry/MillGeometry.hpp"
#include "geometry/ScreenDeckGeometry.hpp"
#include "mesh/StlFile.hpp"
#include "mesh/TriangleMesh.hpp"
#include "motions/RotationMotion.hpp"
#include "walls/MeshWall.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

using namespace dem;

namespace {

/// The outside of the unit cube [0, 1]^3 as 12 triangles, normals outwards.
std::vector<Triangle> cube() {
    std::vector<Triangle> t;
    auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
        t.push_back({a, b, c});
        t.push_back({a, c, d});
    };
    const Vec3 p000(0, 0, 0), p100(1, 0, 0), p110(1, 1, 0), p010(0, 1, 0);
    const Vec3 p001(0, 0, 1), p101(1, 0, 1), p111(1, 1, 1), p011(0, 1, 1);
    quad(p000, p010, p110, p100); // z = 0, normal -z
    quad(p001, p101, p111, p011); // z = 1
    quad(p000, p100, p101, p001); // y = 0
    quad(p010, p011, p111, p110); // y = 1
    quad(p000, p001, p011, p010); // x = 0
    quad(p100, p110, p111, p101); // x = 1
    return t;
}

} // namespace

TEST(Stl, AsciiAndBinaryRoundTrip) {
    const auto dir = demtest::freshDir("stl_round_trip");
    std::vector<Triangle> tris = demtest::tessellatedPlane(-0.1, 0.3, 0.0, 0.2, 7, 5, 0.3);
    writeStl(dir / "a.stl", tris, true);
    writeStl(dir / "b.stl", tris, false);
    const auto a = readStl(dir / "a.stl"), b = readStl(dir / "b.stl");
    ASSERT_EQ(a.size(), tris.size());
    ASSERT_EQ(b.size(), tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a[t][k], tris[t][k]) << "ASCII keeps all digits";
            EXPECT_LT((b[t][k] - tris[t][k]).norm(), 1e-7 * 0.3) << "binary is single precision";
        }
    // a binary file that starts with the word "solid" is still read as binary
    std::string data = demtest::readText(dir / "b.stl");
    data.replace(0, 5, "solid");
    std::ofstream(dir / "c.stl", std::ios::binary) << data;
    EXPECT_EQ(readStl(dir / "c.stl").size(), tris.size());
}

TEST(Stl, BadFilesAreRefusedByName) {
    const auto dir = demtest::freshDir("stl_bad");
    std::ofstream(dir / "junk.stl") << "this is not a mesh\n";
    std::ofstream(dir / "short.stl") << "solid x\n facet normal 0 0 1\n outer loop\n"
                                     << "  vertex 0 0 0\n  vertex 1 0\n";
    auto message = [](const std::filesystem::path& f) {
        try {
            readStl(f);
        } catch (const CaseError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string junk = message(dir / "junk.stl");
    EXPECT_NE(junk.find("junk.stl:1"), std::string::npos) << junk;
    const std::string bad = message(dir / "short.stl");
    EXPECT_NE(bad.find("short.stl:5"), std::string::npos) << bad;
    EXPECT_NE(bad.find("three numbers"), std::string::npos) << bad;
    EXPECT_NE(message(dir / "missing.stl").find("cannot open"), std::string::npos);
}

TEST(TriangleMesh, CheckNamesOpenEdgesAndDegenerateTriangles) {
    std::vector<Triangle> closed = cube();
    const TriangleMesh c(closed);
    EXPECT_EQ(c.nVertices(), 8u);
    EXPECT_EQ(c.nEdges(), 18u);
    EXPECT_TRUE(c.check().warnings("cube").empty());

    std::vector<Triangle> open = cube();
    open.erase(open.begin(), open.begin() + 2);                      // no floor
    open.push_back({Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(2.5, 0, 0)}); // zero area
    const MeshReport r = TriangleMesh(open).check();
    EXPECT_EQ(r.degenerate, std::vector<std::int32_t>{10});
    EXPECT_EQ(r.openEdges.size(), 4u + 1u) << "four walls lost their floor edge, and the sliver";
    const auto w = r.warnings("wall 'x'");
    ASSERT_EQ(w.size(), 2u);
    EXPECT_NE(w[0].find("triangle 10"), std::string::npos) << w[0];
    EXPECT_NE(w[1].find("open edge"), std::string::npos) << w[1];
}

TEST(TriangleMesh, OneContactPerTouchOfAFaceEdgeOrVertex) {
    // on a tessellated plane: exactly one nearest point wherever the centre is, even right over
    // an edge or a vertex where six triangles meet
    const TriangleMesh plane(demtest::tessellatedPlane(0, 1, 0, 1, 10, 10));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.1, 0.9);
    MeshPoint out[4];
    for (int k = 0; k < 2000; ++k) {
        Vec3 c(u(rng), u(rng), 0.004);
        if (k % 4 == 1) c.x() = 0.1 * std::round(10 * c.x()); // on an edge line
        if (k % 4 == 2) c.x() = 0.1 * std::round(10 * c.x()), c.y() = 0.1 * std::round(10 * c.y());
        if (k % 4 == 3) c.y() = c.x(); // on a diagonal
        ASSERT_EQ(plane.nearestPoints(c, 0.005, out, 4), 1) << c.transpose();
        EXPECT_NEAR(out[0].distance, 0.004, 1e-15);
        EXPECT_LT((out[0].point - Vec3(c.x(), c.y(), 0)).norm(), 1e-15);
    }
    // outside a cube: a face, an edge (one contact, not one per triangle) and a corner
    const TriangleMesh box(cube());
    const int nT = 12, nE = 18;
    ASSERT_EQ(box.nearestPoints(Vec3(0.5, 0.3, 1.1), 0.2, out, 4), 1);
    EXPECT_LT(out[0].feature, nT);
    ASSERT_EQ(box.nearestPoints(Vec3(1.05, 0.4, 1.05), 0.2, out, 4), 1);
    EXPECT_GE(out[0].feature, nT);
    EXPECT_LT(out[0].feature, nT + nE);
    EXPECT_NEAR(out[0].distance, std::sqrt(2.0) * 0.05, 1e-15);
    ASSERT_EQ(box.nearestPoints(Vec3(1.05, 1.05, 1.05), 0.2, out, 4), 1);
    EXPECT_GE(out[0].feature, nT + nE);
    // near the edge but over a face: the face only (the edge is farther and not a minimum)
    ASSERT_EQ(box.nearestPoints(Vec3(0.98, 0.4, 1.05), 0.2, out, 4), 1);
    EXPECT_LT(out[0].feature, nT);
    // inside the cube's corner: three faces, each its own contact
    ASSERT_EQ(box.nearestPoints(Vec3(0.05, 0.06, 0.07), 0.1, out, 4), 3);
    for (int k = 0; k < 3; ++k)
        EXPECT_LT(out[k].feature, nT);
}

TEST(MeshWall, SphereRollsAndSlidesOnATessellatedInclineAsOnAPlane) {
    const double theta = 20.0 * kPi / 180.0, g = 9.81;
    const Vec3 downSlope(std::cos(theta), 0.0, -std::sin(theta));
    // mu above 2/7 tan(theta) = 0.104: rolls; below: slides
    for (const double mu : {0.5, 0.05}) {
        const double expected = mu > 2.0 / 7.0 * std::tan(theta)
                                    ? 5.0 / 7.0 * g * std::sin(theta)
                                    : g * (std::sin(theta) - mu * std::cos(theta));
        const double cell = 0.002;
        auto onMesh = demtest::incline(true, theta, mu, cell);
        auto onPlane = demtest::incline(false, theta, mu, cell);
        onMesh->initialise();
        onPlane->initialise();
        const double weight = onMesh->particles.mass[0] * g;
        const double tEnd = 0.12;
        const Vec3 x0 = onMesh->particles.x[0];
        double worst = 0.0;
        while (onMesh->time() < tEnd) {
            onMesh->step();
            onPlane->step();
            ASSERT_EQ(onMesh->contactStats().wallContacts, 1u)
                << "one contact, t " << onMesh->time();
            // the contact force (total minus gravity) as on the analytic plane, every step
            const Vec3 fm =
                onMesh->particles.force[0] - onMesh->particles.mass[0] * onMesh->gravity;
            const Vec3 fp =
                onPlane->particles.force[0] - onPlane->particles.mass[0] * onPlane->gravity;
            worst = std::max(worst, (fm - fp).norm() / weight);
        }
        EXPECT_LT(worst, 0.01) << "mu " << mu << ": mesh force off the plane's by " << worst;
        // travelled 0.5 a t^2 along the slope, across the edges of more than eight cells
        const double s = (onMesh->particles.x[0] - x0).dot(downSlope);
        const double t = onMesh->time();
        EXPECT_NEAR(2.0 * s / (t * t), expected, 0.01 * expected) << "mu " << mu;
        EXPECT_GT(s, 8 * cell);
    }
}

TEST(MillGeometry, GeneratedMillHasTheRequestedDimensions) {
    MillSpec m;
    m.diameter = 0.6;
    m.length = 0.3;
    m.centre = Vec3(0.1, 0.2, 0.3);
    m.axis = Vec3::UnitY();
    m.lifters = {8, 0.04, 0.03, 15.0};
    const std::vector<Triangle> tris = millTriangles(m);
    const TriangleMesh mesh(tris);
    EXPECT_TRUE(mesh.check().warnings("mill").empty()) << "closed, manifold, no slivers";
    double rMin = 1e9, rMax = 0, yMin = 1e9, yMax = -1e9;
    for (std::size_t v = 0; v < mesh.nVertices(); ++v) {
        const Vec3 d = mesh.vertex(v) - m.centre;
        const double rad = std::hypot(d.x(), d.z());
        yMin = std::min(yMin, d.y()), yMax = std::max(yMax, d.y());
        if (std::abs(std::abs(d.y()) - 0.15) < 1e-12) continue; // the end walls' own vertices
        rMin = std::min(rMin, rad), rMax = std::max(rMax, rad);
    }
    EXPECT_NEAR(rMax, 0.3, 1e-12) << "shell radius";
    EXPECT_NEAR(yMax - yMin, 0.3, 1e-12) << "length";
    // lifter tops: radius R - h at the bar's centre line, so the corners sit a little further out
    EXPECT_NEAR(rMin, std::hypot(0.3 - 0.04, 0.015), 1e-12);
    // face angle: the slanted face from the top corner to the foot makes 15 degrees with the
    // radial direction through the bar's centre line
    const std::vector<Eigen::Vector2d> prof = millProfile(m);
    const Eigen::Vector2d foot = prof[0], top = prof[1];
    const double angle = std::atan2(foot.y() - top.y(), foot.x() - top.x());
    EXPECT_NEAR(std::abs(angle) * 180.0 / kPi, 15.0, 1e-9);
    // 8 lifters: the profile has 8 innermost plateaus
    int tops = 0;
    for (const auto& q : prof)
        tops += std::abs(q.norm() - rMin) < 1e-9;
    EXPECT_EQ(tops, 16);
    // STL round trip keeps the mill to single precision
    const auto dir = demtest::freshDir("mill_stl");
    writeStl(dir / "mill.stl", tris);
    EXPECT_EQ(readStl(dir / "mill.stl").size(), tris.size());
}

namespace {

struct MillBall {
    double highestContact = 0.0; ///< angle from the bottom, degrees, of the highest contact
    double inContact = 0.0;      ///< fraction of the steps with a contact
    double lowest = 1e9;         ///< least distance of its centre from the axis
    std::size_t missed = 0;      ///< steps where the sweep's contacts differ from a fresh search
};

/// A steel ball in a small mill with six lifters turning at a fraction of the critical speed:
/// where it touches the mill over three turns, after two to settle into its motion.
MillBall ballInMill(double criticalFraction) {
    auto s = demtest::makeSim(7800.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 2e5, 0.3, 0.6);
    const double r = 0.01, R = 0.15;
    const double omega = criticalFraction * std::sqrt(9.81 / (R - r));
    demtest::addTurningMill(*s, 0.06, {6, 0.025, 0.012, 10.0}, omega);
    s->particles.addSphere(0, 0, r, 7800.0, Vec3(0.0, 0.0, -R + r + 0.03));
    s->dt = s->minCollisionTime(1.0) / 30.0;
    s->skin = 0.002;
    s->initialise();
    const double period = 2 * kPi / omega;
    MillBall b;
    std::size_t steps = 0, touching = 0;
    while (s->time() < 5 * period) {
        s->step();
        if (s->time() < 2 * period) continue;
        ++steps;
        // the moving mesh's candidates are kept between rebuilds: no touch may go unseen
        WallTouch fresh[Wall::kMaxTouches];
        const int n = s->walls[0]->touchesOf(s->particles, 0, fresh, 0.0);
        b.missed += static_cast<std::size_t>(n) != s->contactStats().wallContacts;
        const Vec3 x = s->particles.x[0];
        b.lowest = std::min(b.lowest, std::hypot(x.x(), x.z()));
        if (s->contactStats().wallContacts == 0) continue;
        ++touching;
        b.highestContact =
            std::max(b.highestContact, std::atan2(std::abs(x.x()), -x.z()) * 180 / kPi);
    }
    b.inContact = static_cast<double>(touching) / static_cast<double>(steps);
    return b;
}

} // namespace

TEST(MeshWall, BallCentrifugesAboveCriticalSpeedOnly) {
    // above critical (Fr = w^2 R / g > 1) the ball goes round with the shell, pressed to it (it
    // may chatter, e = 0.3, but never leaves the band of the lifters); below, it leaves the
    // shell before the top and flies across the mill
    const double R = 0.15, r = 0.01, h = 0.025;
    const MillBall fast = ballInMill(1.4), slow = ballInMill(0.6);
    EXPECT_GT(fast.highestContact, 175.0);
    EXPECT_GT(fast.lowest, R - r - h);
    EXPECT_GT(fast.inContact, 0.5);
    EXPECT_LT(slow.highestContact, 160.0);
    EXPECT_LT(slow.lowest, R - r - h);
    EXPECT_EQ(fast.missed, 0u);
    EXPECT_EQ(slow.missed, 0u);
}

TEST(MeshWall, TurningLiftersFindABallAtRest) {
    // No gravity: the ball never moves until a lifter reaches it, so nothing but the mesh's own
    // travel can trigger the rebuild that makes it a candidate. Every step, the sweep's touches
    // must equal a fresh search, and the lifter must strike the ball.
    auto s = demtest::makeSim(7800.0);
    demtest::setLinearLaw(*s, 2e5, 0.3, 0.6);
    const double omega = 5.0;
    demtest::addTurningMill(*s, 0.06, {6, 0.025, 0.012, 10.0}, omega);
    // in the lifters' band, half way between two of them (lifters at multiples of 60 degrees)
    const double rad = 0.15 - 0.0125, a = 30.0 * kPi / 180.0;
    // (the profile's angle 0 lies along one axis square to the mill's; 30 degrees from it in
    // the x-z plane is between lifters whichever that is, as they are 60 degrees apart)
    s->particles.addSphere(0, 0, 0.004, 7800.0, Vec3(rad * std::cos(a), 0.0, rad * std::sin(a)));
    s->dt = s->minCollisionTime(1.0) / 30.0;
    s->skin = 0.001;
    s->initialise();
    ASSERT_EQ(s->contactStats().wallContacts, 0u) << "starts clear of the lifters";
    std::size_t missed = 0, touched = 0;
    while (s->time() < 2 * kPi / 6 / omega) { // a sixth of a turn: one lifter passes
        s->step();
        WallTouch fresh[Wall::kMaxTouches];
        const int n = s->walls[0]->touchesOf(s->particles, 0, fresh, 0.0);
        missed += static_cast<std::size_t>(n) != s->contactStats().wallContacts;
        touched += s->contactStats().wallContacts;
    }
    EXPECT_EQ(missed, 0u);
    EXPECT_GT(touched, 0u) << "a lifter struck the ball";
    EXPECT_GT(s->particles.v[0].norm(), 0.1) << "and set it moving";
}

TEST(HopperGeometry, GeneratedHoppersHaveTheRequestedShape) {
    for (const auto kind : {HopperSpec::Kind::Conical, HopperSpec::Kind::Wedge}) {
        HopperSpec h;
        h.kind = kind;
        h.outlet = Vec3(0.1, 0.2, 0.3);
        h.outletSize = 0.025;
        h.length = 0.08;
        h.halfAngle = 30.0;
        h.height = 0.05;
        h.binHeight = 0.04;
        const std::vector<Triangle> tris = hopperTriangles(h);
        const TriangleMesh mesh(tris);
        const MeshReport r = mesh.check();
        EXPECT_TRUE(r.degenerate.empty());
        EXPECT_TRUE(r.nonManifold.empty());
        const double top = 0.0125 + 0.05 * std::tan(30.0 * kPi / 180.0);
        EXPECT_NEAR(hopperTopHalfSize(h), top, 1e-15);
        // open only along the outlet and the top rim; every normal faces the inside
        const Vec3 inside = h.outlet + Vec3(0, 0, 0.06);
        for (std::size_t t = 0; t < mesh.nTriangles(); ++t) {
            const Vec3 centre =
                (mesh.vertex(mesh.triangle(t)[0]) + mesh.vertex(mesh.triangle(t)[1]) +
                 mesh.vertex(mesh.triangle(t)[2])) /
                3.0;
            EXPECT_GT((inside - centre).dot(mesh.normal(t)), 0.0) << "triangle " << t;
        }
        for (const std::int32_t t : r.openEdges) {
            double zMin = 1e9, zMax = -1e9;
            for (int k = 0; k < 3; ++k) {
                const double z = mesh.vertex(mesh.triangle(t)[k]).z() - h.outlet.z();
                zMin = std::min(zMin, z), zMax = std::max(zMax, z);
            }
            EXPECT_TRUE(zMin < 1e-12 || zMax > 0.09 - 1e-12) << "open edge inside, triangle " << t;
        }
        // the walls make the requested angle: a vertex at mid-height of the cone sits at the
        // radius (or half-width) the angle gives
        double rAtMid = -1;
        for (std::size_t v = 0; v < mesh.nVertices(); ++v) {
            const Vec3 d = mesh.vertex(v) - h.outlet;
            if (std::abs(d.z() - 0.025) > 1e-3) continue;
            const double rr =
                kind == HopperSpec::Kind::Conical ? std::hypot(d.x(), d.y()) : std::abs(d.x());
            const double expected = 0.0125 + d.z() * std::tan(30.0 * kPi / 180.0);
            EXPECT_NEAR(rr, expected, 1e-12);
            rAtMid = rr;
        }
        EXPECT_GT(rAtMid, 0.0) << "a ring near mid-height";
    }
}

TEST(ScreenDeckGeometry, DeckHasTheRequestedApertureAndOpenArea) {
    for (const bool slotted : {false, true}) {
        ScreenDeckSpec s;
        s.width = 0.06;
        s.panels = {{0.12, 22.0}, {0.12, 12.0}};
        s.slotted = slotted;
        s.aperture = 0.006;
        s.slotLength = 0.02;
        s.openArea = 0.45;
        s.thickness = 0.0; // one surface: its area is the solid part
        const DeckLayout L = deckLayout(s);
        EXPECT_NEAR(L.openArea, 0.45, 1e-12) << "whole cells: the open area is exact";
        EXPECT_NEAR(L.pitchAcross - L.bar, 0.006, 1e-15);
        EXPECT_NEAR(L.pitchAlong - L.bar, slotted ? 0.02 : 0.006, 1e-15);
        const TriangleMesh mesh(screenDeckTriangles(s));
        double area = 0.0, panelArea = 0.0;
        for (std::size_t t = 0; t < mesh.nTriangles(); ++t)
            area += mesh.area(t);
        for (std::size_t k = 0; k < s.panels.size(); ++k)
            panelArea += L.cellsAlong[k] * L.pitchAlong * L.width;
        EXPECT_NEAR(1.0 - area / panelArea, 0.45, 1e-9) << "the mesh's holes are the apertures";
        EXPECT_TRUE(mesh.check().nonManifold.empty());
        // the panels share the vertices of their joint (no two vertices nearly coincide)
        double closest = 1e9;
        for (std::size_t u = 0; u < mesh.nVertices(); ++u)
            for (std::size_t v = u + 1; v < mesh.nVertices(); ++v)
                closest = std::min(closest, (mesh.vertex(u) - mesh.vertex(v)).norm());
        EXPECT_GT(closest, 1e-4);
        // the second panel slopes at 12 degrees: its top surface normals
        int steep = 0, flat = 0;
        for (std::size_t t = 0; t < mesh.nTriangles(); ++t) {
            const double tilt = std::acos(std::abs(mesh.normal(t).z())) * 180.0 / kPi;
            steep += std::abs(tilt - 22.0) < 1e-9;
            flat += std::abs(tilt - 12.0) < 1e-9;
        }
        EXPECT_GT(steep, 0);
        EXPECT_GT(flat, 0);
        EXPECT_EQ(steep + flat, static_cast<int>(mesh.nTriangles()));
    }
    // thickness: the apertures get walls as deep as the deck, and the deck closes up
    ScreenDeckSpec thick;
    thick.panels = {{0.1, 15.0}};
    thick.thickness = 0.002;
    const TriangleMesh m(screenDeckTriangles(thick));
    EXPECT_TRUE(m.check().openEdges.empty()) << "a thick single panel is a closed solid";
}

TEST(ChuteAndTerrain, GeneratedSurfacesFaceTheFlow) {
    ChuteSpec c;
    c.length = 0.5;
    c.width = 0.1;
    c.angle = 30.0;
    c.sideHeight = 0.05;
    const TriangleMesh chute(chuteTriangles(c));
    EXPECT_TRUE(chute.check().degenerate.empty());
    double floorArea = 0.0, sideArea = 0.0;
    for (std::size_t t = 0; t < chute.nTriangles(); ++t) {
        const Vec3& n = chute.normal(t);
        if (n.z() > 0.5) {
            floorArea += chute.area(t);
            EXPECT_NEAR(std::acos(n.z()) * 180.0 / kPi, 30.0, 1e-9);
        } else {
            sideArea += chute.area(t);
            EXPECT_NEAR(std::abs(n.y()), 1.0, 1e-12) << "vertical sides";
        }
    }
    EXPECT_NEAR(floorArea, 0.5 * 0.1, 1e-12);
    // vertical sides over a sloping floor: parallelograms of vertical height 0.05
    EXPECT_NEAR(sideArea, 2 * 0.5 * 0.05 * std::cos(30.0 * kPi / 180.0), 1e-12);

    // terrain: a tilted plane z = 0.2 x - 0.1 y from a height grid, read from a file
    const auto dir = demtest::freshDir("terrain");
    {
        std::ofstream f(dir / "heights.txt");
        f << "# x rows, y columns\n";
        for (int i = 0; i < 5; ++i) {
            for (int j = 0; j < 4; ++j)
                f << 0.2 * (0.1 * i) - 0.1 * (0.1 * j) << " ";
            f << "\n";
        }
    }
    const auto z = readHeightGrid(dir / "heights.txt");
    ASSERT_EQ(z.size(), 5u);
    ASSERT_EQ(z[0].size(), 4u);
    const TriangleMesh ground(terrainTriangles(z, 0.0, 0.0, 0.1, 0.1));
    EXPECT_EQ(ground.nTriangles(), 2u * 4u * 3u);
    const Vec3 n = Vec3(-0.2, 0.1, 1.0).normalized();
    for (std::size_t t = 0; t < ground.nTriangles(); ++t)
        EXPECT_LT((ground.normal(t) - n).norm(), 1e-12);
    // a sphere above it touches it once, at the foot of the perpendicular
    MeshPoint out[4];
    const Vec3 c0(0.2, 0.15, 0.2 * 0.2 - 0.1 * 0.15);
    ASSERT_EQ(ground.nearestPoints(c0 + 0.01 * n, 0.02, out, 4), 1);
    EXPECT_NEAR(out[0].distance, 0.01, 1e-14);
    // a ragged grid is refused with the line
    std::ofstream(dir / "bad.txt") << "0 0 0\n0 0\n";
    try {
        readHeightGrid(dir / "bad.txt");
        ADD_FAILURE() << "a ragged grid was read";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
    }
}

TEST(TriangleMesh, ShallowConcaveFoldIsOneSurfaceDeepCornerTwo) {
    // A valley of two faces meeting at x = 0: flat for x < 0, rising at `fold` for x > 0. A
    // sphere centred at distance r - delta from the surface (its nearer face) overlaps it by
    // delta: on a shallow, faceted fold that is one contact of depth delta wherever it is
    // (as on the smooth surface the facets stand for), never two of about delta each near the
    // fold; in a deep corner it is a contact with each face.
    const double r = 0.005, delta = 1e-5;
    for (const double foldDeg : {3.75, 10.0, 90.0}) {
        const double fold = foldDeg * kPi / 180.0;
        const Vec3 up(-std::sin(fold), 0.0, std::cos(fold)); // the rising face's normal
        auto rise = [&](double x) { return Vec3(x * std::cos(fold), 0.0, x * std::sin(fold)); };
        std::vector<Triangle> soup;
        const Vec3 y(0, 0.05, 0);
        const Vec3 a0(-0.05, 0, 0), a1(0, 0, 0), b1 = rise(0.05);
        soup.push_back({Vec3(a0 - y), Vec3(a1 - y), Vec3(a1 + y)});
        soup.push_back({Vec3(a0 - y), Vec3(a1 + y), Vec3(a0 + y)});
        soup.push_back({Vec3(a1 - y), Vec3(b1 - y), Vec3(b1 + y)});
        soup.push_back({Vec3(a1 - y), Vec3(b1 + y), Vec3(a1 + y)});
        const TriangleMesh mesh(soup);
        const double h = r - delta;
        // right over the fold, as far from both faces
        const Vec3 nA = Vec3::UnitZ();
        const Vec3 mid = h * (nA + up) / (1.0 + nA.dot(up)) + Vec3(0, 0.0013, 0);
        MeshPoint near[4];
        const int nMid = mesh.nearestPoints(mid, r, near, 4);
        if (foldDeg > 20.0) {
            EXPECT_EQ(nMid, 2) << "a deep corner touches both faces";
            continue;
        }
        EXPECT_EQ(nMid, 1) << foldDeg << " deg, over the fold";
        for (int k = 0; k <= 400; ++k) {
            const double x = -0.006 + 0.012 * k / 400.0;
            // the lowest centre at x that is h from both faces
            const double zA = h;
            const double zB = (h - x * up.x()) / up.z(); // (c - 0).up = h
            const Vec3 c(x, 0.0013, std::max(zA, zB));
            const int n = mesh.nearestPoints(c, r, near, 4);
            ASSERT_EQ(n, 1) << foldDeg << " deg, x " << x;
            EXPECT_NEAR(r - near[0].distance, delta, 1e-12) << foldDeg << " deg, x " << x;
        }
        // a superquadric across the fold likewise: lowered until its deepest touch is delta,
        // one touch wherever it is
        const MeshWall wall("valley", 1, Motion{}, mesh);
        ParticleStore p;
        Superquadric sq;
        sq.halfAxes = Vec3(0.004, 0.003, 0.0025);
        sq.n1 = sq.n2 = 4.0;
        p.addSuperquadric(0, 0, sq, 2500.0, Vec3::Zero(),
                          Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())));
        for (int k = 0; k <= 100; ++k) {
            const double x = -0.006 + 0.012 * k / 100.0;
            double lo = 0.001, hi = 0.01; // overlap falls as the body rises
            WallTouch t[Wall::kMaxTouches];
            for (int it = 0; it < 80; ++it) {
                p.x[0] = Vec3(x, 0.0013, 0.5 * (lo + hi));
                const int n = wall.touchesOf(p, 0, t, 0.0);
                double deepest = 0.0;
                for (int j = 0; j < n; ++j)
                    deepest = std::max(deepest, t[j].overlap);
                (deepest > delta ? lo : hi) = 0.5 * (lo + hi);
            }
            p.x[0] = Vec3(x, 0.0013, hi);
            EXPECT_EQ(wall.touchesOf(p, 0, t, 0.0), 1)
                << "superquadric, " << foldDeg << " deg, x " << x;
        }
    }
}

TEST(TriangleMesh, SignedDistanceIsTheBoxsOwnInsideAndOut) {
    // the unit cube: outside, the distance to the box; inside, minus the distance to its
    // nearest face; everywhere to round-off, faces, edges and corners alike (the points come
    // as near to them as the sampling gives)
    const TriangleMesh m(cube());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.6, 1.6);
    int inside = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3 c(u(rng), u(rng), u(rng));
        double exact;
        const Vec3 clamped = c.cwiseMax(Vec3::Zero()).cwiseMin(Vec3::Ones());
        if ((clamped - c).norm() > 0.0)
            exact = (clamped - c).norm();
        else {
            exact = -std::min({c.x(), c.y(), c.z(), 1 - c.x(), 1 - c.y(), 1 - c.z()});
            ++inside;
        }
        ASSERT_NEAR(m.signedDistance(c, 3.0), exact, 1e-12) << c.transpose();
    }
    EXPECT_GT(inside, 250); // (1 / 2.2)^3 of them
    // nothing within reach: +reach
    EXPECT_EQ(m.signedDistance(Vec3(3, 3, 3), 0.5), 0.5);
}

TEST(MeshWall, SignedDistanceFollowsTheWallsMotion) {
    // the cube turned by a quarter turn about z through the origin: it then spans x in [-1, 0]
    const Motion turn = rotationMotion(Vec3::Zero(), Vec3::UnitZ(), M_PI / 2);
    MeshWall w("cube", 0, turn, TriangleMesh(cube()));
    w.setTime(1.0);
    EXPECT_NEAR(w.signedDistance(Vec3(-0.5, 0.5, 0.5), 2.0), -0.5, 1e-12);
    EXPECT_NEAR(w.signedDistance(Vec3(0.5, 0.5, 0.5), 2.0), 0.5, 1e-12);
    // a mill's lifters lie behind its surface (its normals face the charge)
    MillSpec spec;
    spec.diameter = 1.0;
    spec.length = 0.4;
    spec.lifters = {8, 0.05, 0.06, 10.0};
    const TriangleMesh mill(millTriangles(spec));
    // about the axis x the mill's (u, v) frame is (y, z), and the first lifter stands at +u:
    // its middle, 2.5 cm inside the shell, is solid; points of the charge are not, at their
    // distance to the nearest triangle
    EXPECT_LT(mill.signedDistance(Vec3(0, 0.5 - 0.025, 0), 1.0), 0.0);
    for (const double r : {0.1, 0.3, 0.44}) {
        const Vec3 c(0.05, r * std::cos(M_PI / 8), r * std::sin(M_PI / 8));
        double nearest = 1e300;
        for (std::size_t t = 0; t < mill.nTriangles(); ++t)
            nearest = std::min(nearest, mill.distanceTo(static_cast<std::int32_t>(t), c));
        EXPECT_NEAR(mill.signedDistance(c, 1.0), nearest, 1e-12) << r;
    }
}

// The triangle budget's estimates (checked before a wall is built) hold what the generators
// make: never below, at most twice, over mills with and without lifters and end walls, long
// and short, and conical and wedge hoppers tall and short. Before, a mill's estimate counted
// the facets around only, and a mill 205 m long built 1.7 million triangles past a budget
// of 2000 (found by the caseFile fuzzer).
TEST(GeneratedWalls, TriangleEstimatesHoldWhatTheGeneratorsMake) {
    for (const double length : {0.05, 1.0, 12.0})
        for (const int lifters : {0, 8, 40})
            for (const bool ends : {true, false}) {
                MillSpec m;
                m.diameter = 5.0;
                m.length = length;
                m.endWalls = ends;
                m.lifters.count = lifters;
                m.lifters.height = 0.15;
                m.lifters.topWidth = 0.1;
                const double made = static_cast<double>(millTriangles(m).size());
                const double est = millTriangleEstimate(m);
                EXPECT_GE(est, made) << length << " m, " << lifters << " lifters, ends " << ends;
                EXPECT_LE(est, 2.0 * made) << length << " m, " << lifters << " lifters";
            }
    for (const auto kind : {HopperSpec::Kind::Conical, HopperSpec::Kind::Wedge})
        for (const double height : {0.05, 2.0})
            for (const double bin : {0.0, 0.5}) {
                HopperSpec h;
                h.kind = kind;
                h.outletSize = 0.1;
                h.length = 3.0;
                h.halfAngle = 30.0;
                h.height = height;
                h.binHeight = bin;
                const double made = static_cast<double>(hopperTriangles(h).size());
                const double est = hopperTriangleEstimate(h);
                EXPECT_GE(est, made) << "height " << height << ", bin " << bin;
                EXPECT_LE(est, 2.0 * made) << "height " << height << ", bin " << bin;
            }
}
