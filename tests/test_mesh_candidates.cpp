// ctest-label: unit
// The mesh broad phase: the search grid finds every triangle within reach (long thin shell and
// fan triangles included), and a candidate's short list of triangles, kept in the mesh's own
// frame, gives exactly the touches a search of the whole mesh gives while particle and surface
// have each moved less than half a skin - on a turning drum too - whatever the thread count.
#include "mesh/TriangleMesh.hpp"
#include "motions/RotationMotion.hpp"
#include "walls/MeshWall.hpp"
#include "walls/WallContactList.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

using namespace dem;

namespace {

/// A closed drum about y: a shell of 2 x seg long triangles and two fans of seg triangles at
/// the caps, normals inwards (as bench/gen_drum.py writes it).
std::vector<Triangle> drumSoup(double R, double L, int seg) {
    std::vector<Triangle> s;
    auto rim = [&](int k, double y) {
        const double a = 2 * kPi * k / seg;
        return Vec3(R * std::cos(a), y, R * std::sin(a));
    };
    for (int k = 0; k < seg; ++k) {
        addQuad(s, rim(k, 0), rim(k + 1, 0), rim(k + 1, L), rim(k, L));
        s.push_back({Vec3(0, 0, 0), rim(k + 1, 0), rim(k, 0)});
        s.push_back({Vec3(0, L, 0), rim(k, L), rim(k + 1, L)});
    }
    return s;
}

/// Distance from c to triangle t by brute force over a fine sampling is too coarse for a test;
/// instead: the exact distance by projecting onto the plane and the three edges.
double distanceToTriangle(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d) {
    auto segment = [&](const Vec3& p, const Vec3& q) {
        const double t = std::clamp((c - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
        return (c - (p + t * (q - p))).norm();
    };
    const Vec3 n = (b - a).cross(d - a).normalized();
    const Vec3 f = c - (c - a).dot(n) * n; // foot in the plane
    const bool inside = (b - a).cross(f - a).dot(n) >= 0 && (d - b).cross(f - b).dot(n) >= 0 &&
                        (a - d).cross(f - d).dot(n) >= 0;
    if (inside) return std::abs((c - a).dot(n));
    return std::min({segment(a, b), segment(b, d), segment(d, a)});
}

bool sameTouches(const WallTouch* a, int na, const WallTouch* b, int nb) {
    if (na != nb) return false;
    for (int k = 0; k < na; ++k)
        if (a[k].element != b[k].element || a[k].facet != b[k].facet ||
            std::memcmp(&a[k].overlap, &b[k].overlap, sizeof(double)) != 0 ||
            a[k].normal != b[k].normal || a[k].point != b[k].point)
            return false;
    return true;
}

} // namespace

TEST(MeshGrid, FindsEveryTriangleWithinReachOfLongThinShellsAndFans) {
    const double R = 0.1, L = 0.05;
    const std::vector<Triangle> soup = drumSoup(R, L, 96);
    const TriangleMesh mesh(soup);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
    std::vector<std::int32_t> found;
    std::size_t hits = 0;
    for (int q = 0; q < 4000; ++q) {
        // points near the shell and the caps, where particles touch them
        const double a = kPi * u(rng), rad = R * std::sqrt(w(rng)) * 1.02;
        const Vec3 c(rad * std::cos(a), L * (1.1 * w(rng) - 0.05), rad * std::sin(a));
        const double reach = 0.001 + 0.004 * w(rng);
        mesh.trianglesNear(c, reach, found);
        ASSERT_TRUE(std::is_sorted(found.begin(), found.end()));
        std::set<std::int32_t> expected;
        for (std::size_t t = 0; t < soup.size(); ++t)
            if (distanceToTriangle(c, soup[t][0], soup[t][1], soup[t][2]) < reach * (1 - 1e-9))
                expected.insert(static_cast<std::int32_t>(t));
        const std::set<std::int32_t> got(found.begin(), found.end());
        for (const std::int32_t t : expected)
            EXPECT_TRUE(got.count(t)) << "triangle " << t << " within reach of " << c.transpose();
        for (const std::int32_t t : got)
            EXPECT_LT(distanceToTriangle(c, soup[static_cast<std::size_t>(t)][0],
                                         soup[static_cast<std::size_t>(t)][1],
                                         soup[static_cast<std::size_t>(t)][2]),
                      reach * (1 + 1e-9));
        hits += expected.size();
    }
    EXPECT_GT(hits, 2000u) << "the points must come near the surface";
}

// Particles near the shell of a turning drum: the candidates found with a skin, then every
// particle moved by up to half a skin while the drum turns until its rim has moved half a
// skin. Each candidate's touches from its list equal those of a search of the whole mesh, bit
// for bit, and no particle touching the drum is missing from the candidates.
TEST(MeshCandidates, ListedTrianglesGiveTheWholeMeshTouchesWhileTheDrumTurns) {
    const double R = 0.1, L = 0.05, skin = 0.0006, omega = 3.0;
    WallContactList::Walls walls;
    walls.push_back(std::make_unique<MeshWall>("drum", 1,
                                               rotationMotion(Vec3::Zero(), Vec3::UnitY(), omega),
                                               TriangleMesh(drumSoup(R, L, 96))));
    ParticleStore p;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < 6000; ++i) {
        const double r = 0.0015 * (0.8 + 0.4 * u(rng));
        const double a = 2 * kPi * u(rng), rad = R - r - 0.002 * u(rng) + 0.0003;
        const double y = r - 0.0003 + (L - 2 * r + 0.0006) * u(rng);
        p.addSphere(static_cast<ParticleId>(i), 0, r, 2500,
                    Vec3(rad * std::cos(a), y, rad * std::sin(a)));
    }
    walls[0]->setTime(0.2);
    WallContactList one, two;
    one.build(p, walls, skin, 1);
    two.build(p, walls, skin, 2);
    ASSERT_EQ(one.candidates().size(), two.candidates().size());
    for (std::size_t k = 0; k < one.candidates().size(); ++k) {
        const WallCandidate &a = one.candidates()[k], &b = two.candidates()[k];
        ASSERT_EQ(a.particle, b.particle);
        ASSERT_EQ(a.nElements, b.nElements);
        for (std::int32_t e = 0; e < a.nElements; ++e)
            ASSERT_EQ(one.elements()[a.firstElement + static_cast<std::uint32_t>(e)].element,
                      two.elements()[b.firstElement + static_cast<std::uint32_t>(e)].element);
    }
    std::set<std::uint32_t> isCandidate;
    for (const WallCandidate& c : one.candidates()) {
        ASSERT_GE(c.nElements, 1) << "a mesh candidate keeps its triangles";
        isCandidate.insert(c.particle);
    }
    EXPECT_GT(isCandidate.size(), 2000u);
    // move: particles by just under half a skin, the drum until its rim has moved as much
    std::normal_distribution<double> nd(0, 1);
    for (std::size_t i = 0; i < p.size(); ++i)
        p.x[i] += 0.4999 * skin * Vec3(nd(rng), nd(rng), nd(rng)).normalized();
    walls[0]->setTime(0.2 + 0.4999 * skin / (omega * R));
    std::size_t touching = 0, compared = 0;
    WallTouch fresh[Wall::kMaxTouches], listed[Wall::kMaxTouches];
    for (const WallCandidate& c : one.candidates()) {
        const int n = walls[0]->touchesOf(p, c.particle, fresh);
        const int m =
            walls[0]->touchesAmong(p, c.particle, one.elements().data() + c.firstElement,
                                   static_cast<std::size_t>(c.nElements), c.seenAt, listed);
        EXPECT_TRUE(sameTouches(fresh, n, listed, m)) << "particle " << c.particle;
        compared += n > 0;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
        if (walls[0]->touchesOf(p, i, fresh) > 0) {
            ++touching;
            EXPECT_TRUE(isCandidate.count(static_cast<std::uint32_t>(i))) << "particle " << i;
        }
    EXPECT_GT(touching, 1000u);
    EXPECT_EQ(compared, touching);
}
