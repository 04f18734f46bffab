// ctest-label: unit
// Superquadric particles against triangle-mesh walls (contact/ShapeTriangleContact.hpp): the
// shaped search gives a sphere what the distance search gives it; a superquadric over a
// tessellated plane has exactly one touch, the analytic plane's, wherever it is (right over edges
// and vertices, resting flat or turned); a block slides on a tessellated incline with the plane's
// contact force at every step, and rocks to rest on one with the plane's touch at every step; at
// the faces, convex edges and corners of a cube it has one touch with the exact penetration depth
// and direction (known by construction and checked by brute force), also on a turned mesh; and
// cases with superquadrics and mesh walls (an STL box, a mill fed by an inlet) run, bounded.
#include "TestSupport.hpp"

#include "contact/ShapeTriangleContact.hpp"
#include "core/Error.hpp"
#include "shapes/SupportFunction.hpp"
#include "case/Case.hpp"
#include "walls/MeshWall.hpp"
#include "mesh/StlFile.hpp"
#include "mesh/TriangleMesh.hpp"
#include "motions/RotationMotion.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>

using namespace dem;

namespace {

/// Cleary m = 4, half axes 5, 3.5, 2.5 mm
const Superquadric kBody = Superquadric::uniform(0.005, 0.0035, 0.0025, 4.0);

Quat randomRotation(std::mt19937_64& rng) {
    std::normal_distribution<double> nd;
    return Quat(nd(rng), nd(rng), nd(rng), nd(rng)).normalized();
}

/// The body's surface point farthest along the unit world direction dir, from its centre.
Vec3 supportPoint(const Superquadric& s, const Quat& q, const Vec3& dir) {
    return q * superquadricSupport(s, q.conjugate() * dir).point;
}

/// The centre that puts the body's deepest point along -u at p - delta u: an overlap delta with
/// the plane through p of normal u, at p.
Vec3 pressedAt(const Superquadric& s, const Quat& q, const Vec3& p, const Vec3& u, double delta) {
    return p - delta * u - supportPoint(s, q, -u);
}

/// The surface of the box [0, L]^3, normals outwards, each face cut into n x n cells of two
/// triangles (diagonals alternating): every edge of the box is n edges in line, and the faces
/// have flat edges and vertices inside.
std::vector<Triangle> tessellatedCube(double L, int n) {
    auto lattice = [&](const std::array<int, 3>& I) {
        return Vec3(L * I[0] / n, L * I[1] / n, L * I[2] / n);
    };
    std::vector<Triangle> out;
    for (int a = 0; a < 3; ++a)
        for (const int side : {0, n}) {
            // e_b x e_c is the outward normal
            const int b = side == n ? (a + 1) % 3 : (a + 2) % 3;
            const int c = side == n ? (a + 2) % 3 : (a + 1) % 3;
            auto at = [&](int i, int j) {
                std::array<int, 3> I{};
                I[a] = side, I[b] = i, I[c] = j;
                return lattice(I);
            };
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    const Vec3 p = at(i, j), q = at(i + 1, j), r = at(i + 1, j + 1),
                               s = at(i, j + 1);
                    if ((i + j) % 2 == 0) {
                        out.push_back({p, q, r});
                        out.push_back({p, r, s});
                    } else {
                        out.push_back({p, q, s});
                        out.push_back({q, r, s});
                    }
                }
        }
    return out;
}

/// Brute force: the penetration depth of the body (centre x, turned by q) into the box [0, L]^3
/// and its direction u: the distance from x to the boundary of the box grown by the body
/// (box (+) -body, which holds x when they overlap). That boundary is made of patches, one per
/// feature of the box: where its outward normal is u, its point is the feature's point less the
/// body's support point s(-u). So the depth is the least, over the six faces (u their normal),
/// the twelve edges (u along the arc between their faces' normals, sampled and refined by golden
/// sections) and the eight corners (u over their octant), of the distance from x + s(-u) to that
/// face, edge or corner (skipping those farther from x than the least so far plus the bounding
/// radius). For a corner that is the distance from the corner to the body's surface, sampled.
double bruteForceDepth(const Superquadric& s, double bound, const Quat& q, const Vec3& x, double L,
                       Vec3& uBest) {
    double best = HUGE_VAL;
    const auto deepest = [&](const Vec3& u) { return Vec3(x + supportPoint(s, q, -u)); };
    const auto consider = [&](double d, const Vec3& u) {
        if (d < best) best = d, uBest = u;
    };
    for (int a = 0; a < 3; ++a)
        for (const double side : {0.0, L}) {
            Vec3 n = Vec3::Zero();
            n[a] = side > 0.0 ? 1.0 : -1.0;
            const Vec3 d = deepest(n);
            Vec3 onFace = d.cwiseMax(0.0).cwiseMin(L);
            onFace[a] = side;
            consider((d - onFace).norm(), n);
        }
    for (int a = 0; a < 3; ++a)
        for (const double sb : {0.0, L})
            for (const double sc : {0.0, L}) {
                const int b = (a + 1) % 3, c = (a + 2) % 3;
                Vec3 p0 = Vec3::Zero(), n1 = Vec3::Zero(), n2 = Vec3::Zero();
                p0[b] = sb, p0[c] = sc;
                n1[b] = sb > 0.0 ? 1.0 : -1.0;
                n2[c] = sc > 0.0 ? 1.0 : -1.0;
                Vec3 p1 = p0;
                p1[a] = L;
                const Vec3 foot =
                    p0 + std::clamp((x - p0).dot(p1 - p0) / (L * L), 0.0, 1.0) * (p1 - p0);
                if ((foot - x).norm() - bound > best) continue;
                const auto dist = [&](double phi, Vec3& u) {
                    u = std::cos(phi) * n1 + std::sin(phi) * n2;
                    const Vec3 d = deepest(u);
                    Vec3 e = p0;
                    e[a] = std::clamp(d[a], 0.0, L);
                    return (d - e).norm();
                };
                const int N = 2000;
                const double h = 0.5 * kPi / N;
                Vec3 u = Vec3::Zero();
                int kb = 0;
                double db = HUGE_VAL;
                for (int k = 0; k <= N; ++k) {
                    const double d = dist(k * h, u);
                    if (d < db) db = d, kb = k;
                }
                double lo = std::max(0.0, (kb - 1) * h), hi = std::min(0.5 * kPi, (kb + 1) * h);
                const double g = 0.5 * (std::sqrt(5.0) - 1.0);
                for (int it = 0; it < 80; ++it) {
                    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
                    if (dist(m1, u) < dist(m2, u))
                        hi = m2;
                    else
                        lo = m1;
                }
                const double d = dist(0.5 * (lo + hi), u);
                consider(d, u);
            }
    for (int k = 0; k < 8; ++k) {
        const Vec3 sign(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0);
        const Vec3 corner = L * (sign + Vec3::Ones()) / 2.0;
        // no point of the body is farther than its bounding radius from its centre
        if ((corner - x).norm() - bound > best) continue;
        // the patch's distance from x is the depth of the corner in the body: the distance from
        // the corner to the body's surface, sampled by its parametrisation (latitude, longitude)
        // on a grid refined around the best point, if the way out there lies in the octant
        const Mat3 Rq = q.toRotationMatrix();
        const auto dist = [&](double eta, double omega) {
            return (x + Rq * s.surfacePoint(eta, omega) - corner).norm();
        };
        double cEta = 0.0, cOmega = 0.0, h = kPi / 200, db = HUGE_VAL;
        int half = 200;
        for (int level = 0; level < 40; ++level) {
            const double e0 = cEta, o0 = cOmega;
            for (int i = -half / 2; i <= half / 2; ++i)
                for (int j = -half; j <= half; ++j) {
                    const double eta = std::clamp(e0 + i * h, -0.5 * kPi, 0.5 * kPi);
                    const double d = dist(eta, o0 + j * h);
                    if (d < db) db = d, cEta = eta, cOmega = o0 + j * h;
                }
            half = 12, h *= 0.5;
        }
        const Vec3 out = (corner - (x + Rq * s.surfacePoint(cEta, cOmega))).normalized();
        const Vec3 ub = out;
        if (out.cwiseProduct(sign).minCoeff() < 0.0) continue;
        consider(db, ub);
    }
    return best;
}

/// One superquadric and nothing else.
ParticleStore oneBody(const Superquadric& s) {
    ParticleStore p;
    p.addSuperquadric(0, 0, s, 2500.0, Vec3::Zero(), Quat::Identity());
    return p;
}

} // namespace

TEST(ShapeMeshContact, SphereAsTheDistanceSearchGivesIt) {
    // the shaped search with a sphere for the body must find what the distance search finds:
    // the same features, overlaps and normals, on a cube (outside: faces, edges, corners;
    // inside: each face of a concave corner its own touch) and on a tessellated plane
    const TriangleMesh cube(tessellatedCube(0.02, 3));
    const TriangleMesh plane(demtest::tessellatedPlane(-0.02, 0.02, -0.02, 0.02, 10, 10, 0.4));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double r = 0.002;
    int compared = 0, multi = 0;
    for (int k = 0; k < 6000; ++k) {
        const bool onCube = k % 3 != 0;
        const TriangleMesh& mesh = onCube ? cube : plane;
        Vec3 c;
        if (onCube) // anywhere within 1.5 mm of the cube's surface, inside or out
            c = Vec3(-0.0015 + 0.023 * u01(rng), -0.0015 + 0.023 * u01(rng),
                     -0.0015 + 0.023 * u01(rng));
        else
            c = Eigen::AngleAxisd(0.4, Vec3::UnitY()) *
                Vec3(-0.01 + 0.02 * u01(rng), -0.01 + 0.02 * u01(rng), 0.0019 * u01(rng));
        ContactBody b;
        b.x = c;
        b.radius = r;
        MeshShapeTouch t[4];
        MeshPoint q[4];
        const int ns = shapeMeshContacts(mesh, b, t, 4);
        const int nd = mesh.nearestPoints(c, r, q, 4);
        ASSERT_EQ(ns, nd) << "at " << c.transpose();
        for (int m = 0; m < ns; ++m) {
            EXPECT_EQ(t[m].feature, q[m].feature);
            EXPECT_NEAR(t[m].overlap, r - q[m].distance, 1e-12 * r);
            EXPECT_LT((t[m].normal - (c - q[m].point) / q[m].distance).norm(), 1e-9);
            EXPECT_LT((t[m].point -
                       (q[m].point - 0.5 * (c - q[m].point) * (r - q[m].distance) / q[m].distance))
                          .norm(),
                      1e-12);
        }
        compared += ns > 0;
        multi += ns > 1;
    }
    EXPECT_GT(compared, 3000);
    EXPECT_GT(multi, 50) << "concave corners and edges inside the cube";
}

TEST(SuperquadricMesh, OneTouchOnATessellatedPlaneAsOnTheAnalyticPlane) {
    // tilted, so that the triangles' normals carry round-off; 2 mm cells under a 10 mm body
    const double tilt = 0.3;
    const int nc = 20;
    const double x0 = -0.02, x1 = 0.02;
    const Mat3 Rt = Eigen::AngleAxisd(tilt, Vec3::UnitY()).toRotationMatrix();
    const Vec3 n = Rt * Vec3::UnitZ();
    const TriangleMesh tm(demtest::tessellatedPlane(x0, x1, x0, x1, nc, nc, tilt));
    const auto nT = static_cast<std::int32_t>(tm.nTriangles());
    const MeshWall mesh("mesh", 1, Motion{}, tm);
    const PlaneWall plane("plane", 1, Motion{}, Vec3::Zero(), n);
    // Cleary m = 4 and 10, and a two-exponent shape (n1 = 8, n2 = 3)
    const Superquadric shapes[] = {kBody,
                                   Superquadric::uniform(0.004, 0.003, 0.002, 10.0),
                                   {Vec3(0.004, 0.0035, 0.003), 8.0, 3.0}};
    std::vector<ParticleStore> stores;
    for (const Superquadric& sh : shapes)
        stores.push_back(oneBody(sh));
    // grid vertices exactly as tessellatedPlane computes them
    auto at = [&](int i, int j) {
        return Vec3(Rt * Vec3(x0 + (x1 - x0) * i / nc, x0 + (x1 - x0) * j / nc, 0.0));
    };
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::uniform_int_distribution<int> cell(7, 12);
    double worstOverlap = 0.0, worstNormal = 0.0, worstPoint = 0.0;
    for (int k = 0; k < 6000; ++k) {
        // where the deepest point lands: a random point, a vertex where six triangles meet, a
        // point of an edge along x, along y or of a diagonal, and every sixth time resting flat
        // (its flat face down: the support point then jumps for the least turn)
        const int kind = k % 6;
        const Superquadric& body = shapes[(k / 6) % 3];
        ParticleStore& p = stores[static_cast<std::size_t>((k / 6) % 3)];
        const double R = p.radius[0];
        const int i = cell(rng), j = cell(rng);
        const double s = u01(rng);
        Vec3 target;
        if (kind == 0)
            target = Rt * Vec3(0.004 * (2 * u01(rng) - 1), 0.004 * (2 * u01(rng) - 1), 0.0);
        else if (kind == 1 || kind == 5)
            target = at(i, j);
        else if (kind == 2)
            target = at(i, j) + s * (at(i + 1, j) - at(i, j));
        else if (kind == 3)
            target = at(i, j) + s * (at(i, j + 1) - at(i, j));
        else
            target = (i + j) % 2 == 0 ? Vec3(at(i, j) + s * (at(i + 1, j + 1) - at(i, j)))
                                      : Vec3(at(i + 1, j) + s * (at(i, j + 1) - at(i + 1, j)));
        const Quat q = kind == 5 ? Quat(Rt) * Quat(Eigen::AngleAxisd(6.3 * u01(rng), Vec3::UnitZ()))
                                 : randomRotation(rng);
        const double delta = 1e-6 * std::exp(std::log(300.0) * u01(rng)); // 1 to 300 um
        p.q[0] = q;
        p.x[0] = pressedAt(body, q, target, n, delta);
        WallTouch tmh[Wall::kMaxTouches], tp[Wall::kMaxTouches];
        ASSERT_EQ(plane.touchesOf(p, 0, tp, 0.0), 1);
        ASSERT_EQ(mesh.touchesOf(p, 0, tmh, 0.0), 1) << "k " << k << " kind " << kind;
        worstOverlap = std::max(worstOverlap, std::abs(tmh[0].overlap - tp[0].overlap) / delta);
        worstNormal = std::max(worstNormal, (tmh[0].normal - tp[0].normal).norm());
        EXPECT_LT(tmh[0].element, nT) << "a face owns it";
        EXPECT_EQ(tmh[0].facet, tmh[0].element);
        EXPECT_EQ(tmh[0].effRadius, p.equivalentRadius(0));
        // resting flat, where the point is a whole flat face's, it may move by (round-off)^(1/3)
        if (kind != 5) worstPoint = std::max(worstPoint, (tmh[0].point - tp[0].point).norm() / R);
        // and apart: nothing
        p.x[0] = pressedAt(body, q, target, n, -delta);
        ASSERT_EQ(mesh.touchesOf(p, 0, tmh, 0.0), 0) << "k " << k << " kind " << kind;
    }
    EXPECT_LT(worstOverlap, 1e-9);
    EXPECT_LT(worstNormal, 1e-9);
    EXPECT_LT(worstPoint, 1e-9);
    std::cout << "tessellated plane: worst overlap error " << worstOverlap << " (relative), normal "
              << worstNormal << ", point " << worstPoint << " (of the bounding radius)\n";

    // cost of one touch (m = 4), against the analytic plane and a sphere of the same bounding
    // radius
    ParticleStore& p = stores[0];
    const double R = p.radius[0];
    std::vector<std::pair<Vec3, Quat>> poses;
    for (int k = 0; k < 1000; ++k) {
        const Quat q = randomRotation(rng);
        const Vec3 target = Rt * Vec3(0.004 * (2 * u01(rng) - 1), 0.004 * (2 * u01(rng) - 1), 0.0);
        poses.emplace_back(pressedAt(kBody, q, target, n, 5e-5), q);
    }
    ParticleStore ball;
    ball.addSphere(0, 0, R, 2500.0, Vec3::Zero());
    auto timeIt = [&](const Wall& w, ParticleStore& ps) {
        WallTouch t[Wall::kMaxTouches];
        int total = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int rep = 0; rep < 50; ++rep)
            for (const auto& [x, q] : poses) {
                ps.x[0] = x, ps.q[0] = q;
                total += w.touchesOf(ps, 0, t, 0.0);
            }
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count();
        EXPECT_GT(total, 0);
        return us / (50.0 * poses.size());
    };
    std::cout << "cost per touch query: superquadric on mesh " << timeIt(mesh, p)
              << " us, on the analytic plane " << timeIt(plane, p) << " us, sphere on mesh "
              << timeIt(mesh, ball) << " us\n";
}

namespace {

/// A block (m = 6, 6 x 5 x 3 mm) on a plane tilted by theta (gravity -z), analytic or
/// tessellated in cells `cell` wide, its largest face down but tilted by `rock`; released at
/// rest, pressed to the overlap its weight gives.
std::unique_ptr<Simulation> blockOnIncline(bool mesh, double theta, double mu, double e,
                                           double cell, double rock) {
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    const double kn = 1e4;
    demtest::setLinearLaw(*s, kn, e, mu);
    const Mat3 Rt = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix();
    const Vec3 n = Rt * Vec3::UnitZ();
    if (mesh) {
        const int nx = static_cast<int>(std::round(0.16 / cell)), ny = 12;
        s->walls.push_back(
            std::make_unique<MeshWall>("incline", 1, Motion{},
                                       TriangleMesh(demtest::tessellatedPlane(
                                           -0.12, 0.04, -6 * cell, 6 * cell, nx, ny, theta))));
    } else {
        s->walls.push_back(std::make_unique<PlaneWall>("incline", 1, Motion{}, Vec3::Zero(), n));
    }
    const Superquadric block = Superquadric::uniform(0.003, 0.0025, 0.0015, 6.0);
    const Quat q = Quat(Rt) * Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())) *
                   Quat(Eigen::AngleAxisd(rock, Vec3(1, 2, 0).normalized()));
    s->particles.addSuperquadric(0, 0, block, 2500.0, Vec3::Zero(), q);
    const double overlap = s->particles.mass[0] * 9.81 * std::cos(theta) / kn;
    // up the slope, a little off the cells' symmetry lines
    const Vec3 target = Rt * Vec3(-0.1, 0.37 * cell, 0.0);
    s->particles.x[0] = pressedAt(block, q, target, n, overlap);
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.001;
    return s;
}

} // namespace

TEST(SuperquadricMesh, BlockSlidesOnATessellatedInclineAsOnAPlane) {
    // flat on its largest face, it slides (mu below tan theta) across more than eight cells, with
    // the analytic plane's contact force at every step and one contact throughout (the friction
    // tips it onto its leading edge a little: the support point then runs over the cells)
    const double theta = 20.0 * kPi / 180.0, mu = 0.15, g = 9.81, cell = 0.002;
    auto onMesh = blockOnIncline(true, theta, mu, 0.5, cell, 0.0);
    auto onPlane = blockOnIncline(false, theta, mu, 0.5, cell, 0.0);
    onMesh->initialise();
    onPlane->initialise();
    const double weight = onMesh->particles.mass[0] * g;
    const Vec3 downSlope(std::cos(theta), 0.0, -std::sin(theta));
    const Vec3 x0 = onMesh->particles.x[0];
    double worst = 0.0;
    while (onMesh->time() < 0.15) {
        onMesh->step();
        onPlane->step();
        ASSERT_EQ(onMesh->contactStats().wallContacts, 1u) << "t " << onMesh->time();
        const Vec3 fm = onMesh->particles.force[0] - onMesh->particles.mass[0] * onMesh->gravity;
        const Vec3 fp = onPlane->particles.force[0] - onPlane->particles.mass[0] * onPlane->gravity;
        worst = std::max(worst, (fm - fp).norm() / weight);
    }
    EXPECT_LT(worst, 0.01) << "mesh force off the plane's by " << worst << " of the weight";
    std::cout << "block sliding on an incline: worst force difference " << worst
              << " of the weight\n";
    // 0.5 a t^2 along the slope with a = g (sin - mu cos)
    const double s = (onMesh->particles.x[0] - x0).dot(downSlope), t = onMesh->time();
    const double expected = g * (std::sin(theta) - mu * std::cos(theta));
    EXPECT_NEAR(2.0 * s / (t * t), expected, 0.01 * expected);
    EXPECT_GT(s, 8 * cell);
}

TEST(SuperquadricMesh, BlockRocksToRestOnATessellatedIncline) {
    // Dropped tilted onto its edge, it rocks and tumbles to rest on its largest face (friction
    // holds it: mu above tan theta). A rocking block is chaotic: round-off apart, a run on the
    // analytic plane soon differs, so every step the mesh's touch is compared with the plane's
    // for the same state (overlap, direction, and the force that gives); at the end it rests
    // flat at the overlap its weight gives, with one contact.
    const double theta = 0.05, cell = 0.0015;
    auto s = blockOnIncline(true, theta, 0.5, 0.3, cell, 0.15);
    const Vec3 n(std::sin(theta), 0, std::cos(theta));
    s->particles.x[0] += 0.0005 * n; // drop it
    s->initialise();
    const PlaneWall plane("plane", 1, Motion{}, Vec3::Zero(), n);
    double worstOverlap = 0.0, worstNormal = 0.0;
    std::size_t touching = 0;
    while (s->time() < 0.6) {
        s->step();
        WallTouch tm[Wall::kMaxTouches], tp[Wall::kMaxTouches];
        const int nm = s->walls[0]->touchesOf(s->particles, 0, tm, 0.0);
        const int np = plane.touchesOf(s->particles, 0, tp, 0.0);
        ASSERT_EQ(nm, np) << "t " << s->time();
        ASSERT_EQ(s->contactStats().wallContacts, static_cast<std::size_t>(nm));
        if (nm == 0) continue;
        ++touching;
        worstOverlap = std::max(worstOverlap, std::abs(tm[0].overlap - tp[0].overlap) /
                                                  std::max(tp[0].overlap, 1e-9));
        worstNormal = std::max(worstNormal, (tm[0].normal - tp[0].normal).norm());
    }
    EXPECT_GT(touching, 1000u);
    EXPECT_LT(worstOverlap, 1e-9);
    EXPECT_LT(worstNormal, 1e-9);
    const ParticleStore& p = s->particles;
    const double overlap = p.mass[0] * 9.81 * std::cos(theta) / 1e4;
    EXPECT_EQ(s->contactStats().wallContacts, 1u);
    EXPECT_NEAR(p.x[0].dot(n), 0.0015 - overlap, 2e-3 * overlap) << "rest height";
    EXPECT_GT(std::abs((p.q[0] * Vec3::UnitZ()).dot(n)), 1.0 - 1e-6) << "flat";
    EXPECT_LT(p.v[0].norm(), 1e-5);
    EXPECT_LT(p.omega[0].norm(), 2e-2);
}

TEST(SuperquadricMesh, EdgesAndCornersOfACubeAsTheExactPenetration) {
    // The box [0, L]^3 with each face cut into 3 x 3 cells. The body is placed so that its
    // deepest point along -u0 lies delta inside the box at a point of a face, an edge (also where
    // two of an edge's pieces meet) or a corner, u0 in that feature's normal cone: then delta and
    // u0 are the exact penetration depth and direction (h_box(u0) = p.u0 and the body's support
    // point lies on the line through p along u0: the optimality conditions). Checked against a
    // brute-force minimisation over all directions, and for a turned mesh.
    const double L = 0.02;
    const int nc = 3;
    const TriangleMesh tm(tessellatedCube(L, nc));
    const auto nT = static_cast<std::int32_t>(tm.nTriangles());
    const auto nE = static_cast<std::int32_t>(tm.nEdges());
    const Motion turning = rotationMotion(Vec3(0.01, -0.02, 0.03), Vec3(1, 2, 3), 2.0);
    const MeshWall still("cube", 1, Motion{}, tm);
    MeshWall turned("cube", 1, turning, tm);
    turned.setTime(0.7);
    const Mat3 Rw = turning.rotationAt(0.7);
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double worstOverlap = 0.0, worstNormal = 0.0, worstBrute = 0.0;
    int brute = 0;
    // Cleary m = 4, 10 and an ellipsoid, and a two-exponent shape (n1 = 8, n2 = 3)
    const Superquadric shapes[] = {kBody,
                                   Superquadric::uniform(0.004, 0.003, 0.002, 10.0),
                                   Superquadric::uniform(0.005, 0.003, 0.002, 2.0),
                                   {Vec3(0.004, 0.0035, 0.003), 8.0, 3.0}};
    std::vector<ParticleStore> stores;
    for (const Superquadric& sh : shapes)
        stores.push_back(oneBody(sh));
    for (int k = 0; k < 1200; ++k) {
        const Superquadric& body = shapes[(k / 3) % 4];
        ParticleStore& p = stores[static_cast<std::size_t>((k / 3) % 4)];
        const int kind = k % 3; // face, edge, corner
        Vec3 point, u0;
        if (kind == 0) {
            point = Vec3(L * (0.1 + 0.8 * u01(rng)), L * (0.1 + 0.8 * u01(rng)), L);
            if (k % 2) point.x() = L / 3; // on a flat edge inside the face
            u0 = Vec3::UnitZ();
        } else if (kind == 1) { // the edge x = L, z = L
            point = Vec3(L, L * (0.1 + 0.8 * u01(rng)), L);
            if (k % 4 == 1) point.y() = 2 * L / 3; // where two pieces of the edge meet
            // strictly inside the wedge, near its sides too
            const double a = (k % 8 < 4 ? 1e-3 + 0.02 * u01(rng) : u01(rng)) * 0.5 * kPi;
            u0 = Vec3(std::cos(a), 0.0, std::sin(a));
            if (k % 16 >= 8) u0 = Vec3(std::sin(a), 0.0, std::cos(a));
        } else { // the corner (L, L, L)
            point = Vec3(L, L, L);
            u0 = Vec3(0.05 + u01(rng), 0.05 + u01(rng), 0.05 + u01(rng)).normalized();
        }
        const Quat q = randomRotation(rng);
        const double delta = 1e-6 * std::exp(std::log(100.0) * u01(rng)); // 1 to 100 um
        for (const bool turn : {false, true}) {
            const Wall& wall = turn ? static_cast<const Wall&>(turned) : still;
            const Vec3 xRef = pressedAt(body, q, point, u0, delta);
            p.x[0] = turn ? turned.placed(xRef) : xRef;
            p.q[0] = turn ? Quat(Rw) * q : q;
            const Vec3 u = turn ? Vec3(Rw * u0) : u0;
            WallTouch t[Wall::kMaxTouches];
            const int n = wall.touchesOf(p, 0, t, 0.0);
            ASSERT_EQ(n, 1) << "k " << k << " kind " << kind << (turn ? " turned" : "");
            const std::int32_t f = t[0].element;
            if (kind == 0) {
                EXPECT_LT(f, nT);
            }
            if (kind == 1) {
                EXPECT_TRUE(f >= nT && f < nT + nE) << "an edge, k " << k;
            }
            if (kind == 2) {
                EXPECT_GE(f, nT + nE) << "the corner, k " << k;
            }
            EXPECT_GE(t[0].facet, 0);
            EXPECT_LT(t[0].facet, nT);
            worstOverlap = std::max(worstOverlap, std::abs(t[0].overlap - delta) / delta);
            worstNormal = std::max(worstNormal, (t[0].normal - u).norm());
            // the middle of the overlap
            const Vec3 mid =
                turn ? turned.placed(point - 0.5 * delta * u0) : Vec3(point - 0.5 * delta * u0);
            EXPECT_LT((t[0].point - mid).norm(), 1e-9 * L) << "k " << k;
            // apart by delta: nothing
            p.x[0] = turn ? turned.placed(pressedAt(body, q, point, u0, -delta))
                          : pressedAt(body, q, point, u0, -delta);
            EXPECT_EQ(wall.touchesOf(p, 0, t, 0.0), 0) << "k " << k;
        }
        if (k % 40 < 6) { // brute force, for some of each kind and shape
            Vec3 ub;
            const double db =
                bruteForceDepth(body, p.radius[0], q, pressedAt(body, q, point, u0, delta), L, ub);
            worstBrute = std::max(worstBrute, std::abs(db - delta) / delta);
            EXPECT_LT((ub - u0).norm(), 1e-5) << "k " << k << " kind " << kind;
            ++brute;
        }
    }
    EXPECT_LT(worstOverlap, 1e-9);
    EXPECT_LT(worstNormal, 1e-9);
    EXPECT_LT(worstBrute, 1e-8);
    std::cout << "cube: worst overlap error " << worstOverlap << " (relative), normal "
              << worstNormal << "; brute force (" << brute << " cases) agrees to " << worstBrute
              << "\n";
}

namespace {

std::string caseText(const std::string& particles, const std::string& walls, double endTime) {
    return "time:\n  endTime: " + std::to_string(endTime) +
           "\n  stepsPerCollision: 20\n"
           "gravity: [0, 0, -9.81]\n"
           "materials:\n  rock: {density: 2500}\n  steel: {density: 7800}\n" +
           particles + walls +
           "interactions:\n"
           "  - {between: [rock, rock], model: linearSpringDashpot, stiffness: 5000, "
           "restitution: 0.5, friction: 0.5}\n"
           "  - {between: [rock, steel], model: linearSpringDashpot, stiffness: 5000, "
           "restitution: 0.5, friction: 0.4}\n"
           "output:\n  particles: {interval: 0}\n  log: {interval: 0}\n";
}

struct RunResult {
    double maxOverlap = 0.0;  ///< largest overlap over a diameter seen
    double energyRise = 0.0;  ///< largest rise of the mechanical energy above its start and
                              ///< what inlets brought in, J (static walls do no work)
    double energyScale = 0.0; ///< sum of m g over the particles times the box height, J
    std::size_t wallContacts = 0, particles = 0;
};

RunResult runFor(Case& c, double height) {
    Simulation& s = c.sim;
    s.initialise();
    RunResult r;
    const double e0 = s.energy().total();
    while (s.time() < c.control.endTime) {
        s.step();
        r.maxOverlap = std::max(r.maxOverlap, s.contactStats().maxOverlap);
        r.energyRise = std::max(r.energyRise,
                                s.energy().total() - e0 - s.tally().inserted + s.tally().removed);
        r.wallContacts = std::max(r.wallContacts, s.contactStats().wallContacts);
    }
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        r.energyScale += s.particles.mass[i] * 9.81 * height;
    r.particles = s.particles.size();
    return r;
}

} // namespace

TEST(SuperquadricMesh, CasesWithSuperquadricsAndMeshWallsRun) {
    // superquadrics fill a box read from an STL file (a closed cube: the grains land on its
    // floor, in its concave corners and edges) and are fed by an inlet into a generated mill;
    // both runs stay bounded: small overlaps, no energy made
    namespace fs = std::filesystem;
    const fs::path dir = demtest::freshDir("superquadric_mesh_box");
    fs::create_directories(dir / "constant");
    writeStl(dir / "constant" / "box.stl", tessellatedCube(0.03, 6), true);
    std::ofstream(dir / "dem.yaml") << caseText(
        "particles:\n  - material: rock\n    fill:\n"
        "      region: {type: box, min: [0.004, 0.004, 0.004], max: [0.026, 0.026, 0.026]}\n"
        "      diameter: {distribution: uniform, min: 0.003, max: 0.004}\n"
        "      count: 20\n      seed: 3\n"
        "      shape: {type: superquadric, exponent: 4, aspectRatioB: 0.8, aspectRatioC: 0.6}\n",
        "walls:\n  - {name: box, type: mesh, file: constant/box.stl, material: steel}\n", 0.15);
    std::unique_ptr<Case> box;
    ASSERT_NO_THROW(box = loadCase(dir)) << "superquadrics with a mesh wall are accepted";
    const RunResult b = runFor(*box, 0.03);
    EXPECT_EQ(b.particles, 20u);
    EXPECT_GT(b.wallContacts, 5u) << "grains on the floor";
    EXPECT_LT(b.maxOverlap, 0.03);
    EXPECT_LT(b.energyRise, 1e-3 * b.energyScale);
    std::cout << "STL box: max overlap " << b.maxOverlap << " of a diameter, energy rise "
              << b.energyRise / b.energyScale << " of m g H\n";

    const fs::path dir2 = demtest::freshDir("superquadric_mesh_mill");
    std::ofstream(dir2 / "dem.yaml") << caseText(
        "inlets:\n  - name: feed\n    material: rock\n"
        "    region: {type: box, min: [-0.01, -0.01, -0.035], max: [0.01, 0.01, -0.025]}\n"
        "    diameter: {distribution: uniform, min: 0.003, max: 0.004}\n"
        "    shape: {type: superquadric, exponent: 5, aspectRatioB: 0.7, aspectRatioC: 0.5}\n"
        "    numberRate: 400\n    velocity: [0, 0, -0.3]\n    end: 0.04\n",
        "walls:\n  - name: mill\n    type: mill\n    material: steel\n    diameter: 0.1\n"
        "    length: 0.05\n    lifters: {count: 6, height: 0.01, topWidth: 0.006, faceAngle: 20}\n",
        0.12);
    std::unique_ptr<Case> mill;
    ASSERT_NO_THROW(mill = loadCase(dir2)) << "an inlet of superquadrics with a mesh wall";
    const RunResult m = runFor(*mill, 0.1);
    EXPECT_GT(m.particles, 10u);
    EXPECT_GT(m.wallContacts, 5u);
    EXPECT_LT(m.maxOverlap, 0.03);
    EXPECT_GT(m.energyScale, 0.0);
    EXPECT_LT(m.energyRise, 1e-3 * m.energyScale);
    std::cout << "mill with inlet: " << m.particles << " grains, max overlap " << m.maxOverlap
              << " of a diameter, energy rise " << m.energyRise / m.energyScale << " of m g D\n";
}
