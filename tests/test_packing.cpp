// ctest-label: validation
// A monodisperse bed poured into a box settles into a random packing: solid fraction between
// random loose (~0.57 with friction) and random close packing (0.64).
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace dem;

namespace {

/// Solid fraction inside [lo, hi] by point sampling on a fine grid.
double solidFraction(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double h) {
    // bin spheres in cells of size 2 r for the lookup
    const double r = p.radius[0];
    const double c = 2 * r;
    const Vec3 o = lo - Vec3::Constant(2 * c);
    const Eigen::Vector3i n = (((hi - lo).array() + 4 * c) / c).cast<int>() + 1;
    std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(n.prod()));
    auto cellIndex = [&](const Vec3& x, Eigen::Vector3i& ci) {
        ci = ((x - o).array() / c).floor().cast<int>();
        return (ci.array() >= 0).all() && (ci.array() < n.array()).all();
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
        Eigen::Vector3i ci;
        if (cellIndex(p.x[i], ci)) cells[(ci.z() * n.y() + ci.y()) * n.x() + ci.x()].push_back(i);
    }
    std::size_t inside = 0, total = 0;
    for (double z = lo.z() + 0.5 * h; z < hi.z(); z += h)
        for (double y = lo.y() + 0.5 * h; y < hi.y(); y += h)
            for (double x = lo.x() + 0.5 * h; x < hi.x(); x += h) {
                ++total;
                const Vec3 q(x, y, z);
                Eigen::Vector3i ci;
                cellIndex(q, ci);
                bool hit = false;
                for (int dz = -1; dz <= 1 && !hit; ++dz)
                    for (int dy = -1; dy <= 1 && !hit; ++dy)
                        for (int dx = -1; dx <= 1 && !hit; ++dx) {
                            const Eigen::Vector3i cj = ci + Eigen::Vector3i(dx, dy, dz);
                            for (std::size_t i : cells[(cj.z() * n.y() + cj.y()) * n.x() + cj.x()])
                                if ((p.x[i] - q).squaredNorm() < r * r) {
                                    hit = true;
                                    break;
                                }
                        }
                inside += hit;
            }
    return static_cast<double>(inside) / static_cast<double>(total);
}

} // namespace

TEST(Packing, SettledMonodisperseBedIsRandomPacking) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 2e4, 0.4, 0.3);
    s->gravity = Vec3(0, 0, -9.81);
    const double d = 0.004, L = 0.04;
    s->walls.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Zero(), Vec3(L, L, 0.3)));
    FillRequest req;
    req.region = Region::box(Vec3::Zero(), Vec3(L, L, 0.14));
    req.sizes = SizeDistribution::fixed(d);
    req.density = 2500.0;
    req.packing = 0.28;
    std::mt19937_64 rng(17);
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20;
    s->skin = 0.25 * d;
    s->initialise();
    const int steps = static_cast<int>(0.45 / s->dt);
    for (int k = 0; k < steps; ++k)
        s->step();

    const EnergyBudget e = s->energy();
    const double ke = (e.translational + e.rotational) / s->particles.size();
    EXPECT_LT(ke, 1e-9) << "bed has not come to rest";

    // bed height from the highest particle centres; sample away from walls, floor and surface
    double top = 0;
    for (const Vec3& x : s->particles.x)
        top = std::max(top, x.z());
    const Vec3 lo(2 * d, 2 * d, 2 * d), hi(L - 2 * d, L - 2 * d, top - 3 * d);
    ASSERT_GT(hi.z() - lo.z(), 3 * d) << "bed too shallow to sample";
    const double phi = solidFraction(s->particles, lo, hi, d / 25);
    std::printf("settled packing fraction %.4f (%zu particles, bed top %.4f m)\n", phi,
                s->particles.size(), top);
    EXPECT_GT(phi, 0.57);
    EXPECT_LT(phi, 0.64);
}
