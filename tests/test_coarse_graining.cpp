// ctest-label: unit
// Coarse-grained fields (functions/CoarseGraining):
//   - the density field summed over the grid is the mass of the grains in it, to round-off,
//     and its momentum theirs (each particle's weights are normalised over the grid);
//   - inside a simple cubic lattice of spheres the solid fraction is pi d^3 / (6 a^3);
//   - in a settled bed between frictionless walls the vertical stress at each height, summed
//     over the cross-section, carries the weight of what lies above (the horizontal force
//     balance of the slab above: no wall can hold any of it), within 2 %.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/CoarseGraining.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>

using namespace dem;
namespace fs = std::filesystem;

namespace {
CoarseGrainingFunction cg(const std::string& yaml) {
    return CoarseGrainingFunction("cg", Dict(YAML::Load(yaml), "test.yaml", "functions.cg"));
}
} // namespace

TEST(CoarseGraining, FieldsIntegrateToTheGrainsMassAndMomentum) {
    for (const char* kernel : {"lucy", "gaussian"}) {
        SCOPED_TRACE(kernel);
        auto s = demtest::makeSim(2500.0);
        demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double mass = 0.0;
        Vec3 momentum = Vec3::Zero();
        for (int k = 0; k < 300; ++k) {
            // some beyond the grid's x range [0, 0.1], which must not count
            const Vec3 x(0.12 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
            const Vec3 v(u(rng) - 0.5, u(rng) - 0.5, u(rng));
            const std::size_t i =
                s->particles.addSphere(k, 0, 0.001 + 0.002 * u(rng), 2500.0, x, v);
            if (x.x() < 0.1) mass += s->particles.mass[i], momentum += s->particles.mass[i] * v;
        }
        s->dt = 1e-6;
        s->skin = 0.001;
        s->initialise();
        auto f = cg(std::string("{type: coarseGraining, interval: 1e-6, kernel: ") + kernel +
                    ", width: 0.01, grid: {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1], "
                    "divisions: [12, 10, 9]}}");
        const fs::path dir = demtest::freshDir(std::string("cg_mass_") + kernel);
        f.start(*s, dir);
        s->addObserver(f.contactObserver());
        s->step();
        f.maybeExecute(*s);
        const CgFields& r = f.lastRecord();
        ASSERT_EQ(r.samples, 1u);
        double m = 0.0;
        Vec3 p = Vec3::Zero();
        for (std::size_t c = 0; c < r.points.size(); ++c) {
            m += r.density[c] * r.volume[c];
            for (int a = 0; a < 3; ++a)
                p[a] += r.density[c] * r.velocity[3 * c + a] * r.volume[c];
        }
        // the step moved them by 1e-6 v: none crossed x = 0.1 unless within a micron of it
        EXPECT_NEAR(m / mass, 1.0, 1e-6);
        EXPECT_NEAR((p - momentum).norm() / momentum.norm(), 0.0, 1e-5);
        EXPECT_TRUE(fs::exists(dir / "postProcessing/cg/0/cg.xdmf"));
        EXPECT_TRUE(fs::exists(dir / "postProcessing/cg/0/cg_000000.h5"));
    }
}

TEST(CoarseGraining, LatticeSolidFraction) {
    // spheres of 2 mm on a cubic lattice 2.5 mm apart filling [0, 0.05]^3; a Lucy kernel of
    // three spacings (7.5 mm) leaves the lattice's own ripple below 0.1 %, and so does a grid
    // as fine (the weights' normalisation over its points)
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
    const double a = 0.0025, d = 0.002;
    int id = 0;
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            for (int k = 0; k < 20; ++k)
                s->particles.addSphere(id++, 0, 0.5 * d, 2500.0,
                                       Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a));
    s->dt = 1e-6;
    s->skin = 0.0002;
    s->initialise();
    auto f = cg("{type: coarseGraining, interval: 1e-6, width: 0.0075, grid: {type: box, min: [0, "
                "0, 0], max: [0.05, 0.05, 0.05], divisions: [20, 20, 20]}}");
    f.start(*s, demtest::freshDir("cg_lattice"));
    s->addObserver(f.contactObserver());
    s->step();
    f.maybeExecute(*s);
    const CgFields& r = f.lastRecord();
    const double nu = kPi * d * d * d / (6 * a * a * a);
    int checked = 0;
    for (std::size_t c = 0; c < r.points.size(); ++c) {
        const Vec3& x = r.points[c];
        // two cutoffs from the grid's edges: nearer, the weights of the particles within a
        // cutoff of an edge are renormalised over the points inside (none of their mass leaves)
        if ((x.array() < 0.015).any() || (x.array() > 0.05 - 0.015).any()) continue;
        ASSERT_NEAR(r.solidFraction[c], nu, 1e-3 * nu) << x.transpose();
        ASSERT_NEAR(r.density[c], 2500.0 * nu, 1e-3 * 2500.0 * nu);
        EXPECT_NEAR(r.meanDiameter[c], d, 1e-12);
        ++checked;
    }
    EXPECT_EQ(checked, 8 * 8 * 8);
}

TEST(CoarseGraining, SettledBedCarriesTheWeightAbove) {
    const double L = 0.02, g = 9.81;
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -g);
    demtest::setLinearLaw(*s, 5e3, 0.2, 0.5);
    LinearSpringDashpotParams wall;
    wall.kn = 5e3;
    wall.common.restitution = 0.2;
    wall.common.friction = 0.0; // the walls can hold no weight
    s->setLaw(0, 1, std::make_unique<LinearSpringDashpot>(wall));
    s->walls.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Zero(), Vec3(L, L, 0.1)));
    std::mt19937_64 rng(2);
    FillRequest req;
    req.region = Region::box(Vec3::Zero(), Vec3(L, L, 0.06));
    const auto file = demtest::freshDir("cg_sizes") / "sizes.yaml";
    std::ofstream(file) << "d: {distribution: uniform, min: 0.0027, max: 0.0033}\n";
    req.sizes = SizeDistribution::read(Dict::load(file.string()).sub("d"));
    req.density = 2500.0;
    req.count = 400;
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.0005;
    s->initialise();
    while (s->time() < 0.4)
        s->step();
    // then average over 0.05 s of the settled bed; the grid reaches a kernel width beyond the
    // walls and the floor, so that no contact's kernel is cut by the grid's edge
    const double c = 0.006;
    auto f = cg("{type: coarseGraining, interval: 0.05, sampleInterval: 0.001, width: 0.006, "
                "grid: {type: box, min: [-0.006, -0.006, -0.006], max: [0.026, 0.026, 0.04], "
                "divisions: [8, 8, 46]}}");
    demtest::runWithFunction(*s, f, demtest::freshDir("cg_bed"), 0.45);
    const CgFields& r = f.lastRecord();
    ASSERT_GE(r.samples, 49u);
    // per layer of points: the vertical force through it and the weight of the density above
    const int nz = 46, nxy = 64;
    const double dz = 0.046 / nz;
    std::vector<double> force(nz, 0.0), weight(nz, 0.0), layerMass(nz, 0.0);
    double top = 0.0;
    for (std::size_t k = 0; k < s->particles.size(); ++k)
        top = std::max(top, s->particles.x[k].z());
    for (int k = 0; k < nz; ++k)
        for (int q = 0; q < nxy; ++q) {
            const std::size_t p = static_cast<std::size_t>(k * nxy + q);
            force[static_cast<std::size_t>(k)] += r.stress[9 * p + 8] * r.volume[p] / dz;
            layerMass[static_cast<std::size_t>(k)] += r.density[p] * r.volume[p];
        }
    for (int k = nz - 1; k >= 0; --k) // the mass above each layer's points (half its own)
        weight[static_cast<std::size_t>(k)] =
            g * (0.5 * layerMass[static_cast<std::size_t>(k)] +
                 (k + 1 < nz ? weight[static_cast<std::size_t>(k + 1)] / g +
                                   0.5 * layerMass[static_cast<std::size_t>(k + 1)]
                             : 0.0));
    double total = 0.0;
    for (double m : s->particles.mass)
        total += m;
    int checked = 0;
    for (int k = 0; k < nz; ++k) {
        const double z = -0.006 + (k + 0.5) * dz;
        if (z < c || z > top - 2 * c) continue; // the bulk, a kernel from the floor and the top
        EXPECT_NEAR(force[static_cast<std::size_t>(k)] / weight[static_cast<std::size_t>(k)], 1.0,
                    0.02)
            << "z " << z;
        EXPECT_LT(weight[static_cast<std::size_t>(k)], g * total);
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

TEST(CoarseGraining, BadInputNamesTheKey) {
    EXPECT_THROW(cg("{type: coarseGraining, width: 0.01, grid: {type: box, min: [0,0,0], max: "
                    "[1,1,1], divisions: [2,2,2]}}"),
                 CaseError); // no interval
    EXPECT_THROW(cg("{type: coarseGraining, interval: 1, kernel: tophat, width: 0.01, grid: "
                    "{type: box, min: [0,0,0], max: [1,1,1], divisions: [2,2,2]}}"),
                 CaseError);
    EXPECT_THROW(cg("{type: coarseGraining, interval: 1, grid: {type: box, min: [0,0,0], max: "
                    "[1,1,1], divisions: [2,2,2]}}"),
                 CaseError); // no width
}
