// ctest-label: validation
// Janssen's silo (Janssen 1895; Nedderman, Statics and Kinematics of Granular Materials, ch. 3):
// in a silo of diameter D whose walls hold the grains by friction mu_w, the mean vertical
// stress at depth h saturates,
//   sigma_v(h) = rho_b g D / (4 mu_w K) (1 - exp(-4 mu_w K h / D)),
// instead of growing as the hydrostatic rho_b g h. 2300 beads poured into a 40 mm silo settle;
// the coarse-grained fields (functions/CoarseGraining) give the bulk density rho_b, the stress
// ratio K = sigma_rr / sigma_zz in the bulk and the vertical stress profile, which must follow
// Janssen's curve with those and the wall friction (fully mobilised, as Janssen assumes) and
// fall well short of the hydrostatic at the bottom.
#include "TestSupport.hpp"

#include "functions/CoarseGraining.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace dem;

TEST(JanssenSilo, VerticalStressSaturatesAsJanssenPredicts) {
    const double R = 0.02, g = 9.81, muWall = 0.5;
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -g);
    demtest::setLinearLaw(*s, 2e4, 0.3, 0.5);
    LinearSpringDashpotParams wall;
    wall.kn = 2e4;
    wall.common.restitution = 0.3;
    wall.common.friction = muWall;
    s->setLaw(0, 1, std::make_unique<LinearSpringDashpot>(wall));
    s->walls.push_back(std::make_unique<CylinderWall>("silo", 1, Motion{}, Vec3::Zero(),
                                                      Vec3::UnitZ(), R, 0.4, true));
    std::mt19937_64 rng(4);
    FillRequest req;
    const auto dir = demtest::freshDir("janssen");
    std::ofstream(dir / "sizes.yaml") << "d: {distribution: uniform, min: 0.0035, max: 0.0045}\n"
                                         "r: {type: cylinder, base: [0, 0, 0.0], axis: [0, 0, 1], "
                                         "radius: 0.0195, length: 0.3}\n";
    const Dict sizes = Dict::load((dir / "sizes.yaml").string());
    req.region = Region::read(sizes.sub("r"));
    req.sizes = SizeDistribution::read(sizes.sub("d"));
    req.density = 2500.0;
    req.count = 2300;
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.0005;
    s->initialise();
    while (s->time() < 0.6)
        s->step();
    double top = 0.0;
    for (std::size_t k = 0; k < s->particles.size(); ++k)
        top = std::max(top, s->particles.x[k].z());
    // fields over 0.05 s on a grid of rings reaching a cutoff beyond the wall and the floor
    const double c = 0.008, dz = 0.002;
    const int nz = static_cast<int>(std::ceil((top + 2 * c) / dz));
    char yaml[512];
    std::snprintf(yaml, sizeof yaml,
                  "{type: coarseGraining, interval: 0.05, sampleInterval: 0.001, width: %g, "
                  "grid: {type: cylinder, origin: [0, 0, %g], axis: [0, 0, 1], radius: %g, "
                  "length: %g, divisions: [14, 24, %d]}}",
                  c, -c, R + c, nz * dz, nz);
    CoarseGrainingFunction f("cg", Dict(YAML::Load(yaml), "test.yaml", "functions.cg"));
    demtest::runWithFunction(*s, f, dir, 0.65);
    const CgFields& r = f.lastRecord();

    // per layer: the vertical force through the silo's section over its area (the mean
    // vertical stress); in the bulk (a cutoff from the wall, the floor and the top): the
    // density, and sigma_rr and sigma_zz for K
    std::vector<double> sv(static_cast<std::size_t>(nz), 0.0);
    double rhoSum = 0, volSum = 0, srr = 0, szz = 0;
    for (std::size_t p = 0; p < r.points.size(); ++p) {
        const Vec3& x = r.points[p];
        const auto k = static_cast<std::size_t>((x.z() + c) / dz);
        sv[k] += r.stress[9 * p + 8] * r.volume[p] / dz / (kPi * R * R);
        const double rho = std::hypot(x.x(), x.y());
        if (rho < R - c && x.z() > c && x.z() < top - c) {
            const Vec3 n(x.x() / rho, x.y() / rho, 0.0);
            Mat3 S;
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    S(a, b) = r.stress[9 * p + 3 * static_cast<std::size_t>(a) + b];
            srr += n.dot(S * n) * r.volume[p];
            szz += S(2, 2) * r.volume[p];
            rhoSum += r.density[p] * r.volume[p];
            volSum += r.volume[p];
        }
    }
    const double rhoB = rhoSum / volSum, K = srr / szz, D = 2 * R;
    const double lambda = D / (4 * muWall * K);
    std::printf("bed %.4f m, rho_b %.1f kg/m^3, K %.3f, lambda %.4f m\n", top, rhoB, K, lambda);
    int checked = 0;
    double bottomRatio = 0.0;
    for (int k = 0; k < nz; ++k) {
        const double z = -c + (k + 0.5) * dz, h = top - z;
        if (z < c || h < c) continue;
        const double janssen = rhoB * g * lambda * (1.0 - std::exp(-h / lambda));
        std::printf("z %.3f h %.3f sigma_v %.1f Janssen %.1f hydrostatic %.1f\n", z, h,
                    sv[static_cast<std::size_t>(k)], janssen, rhoB * g * h);
        if (h > 2 * c) {
            EXPECT_NEAR(sv[static_cast<std::size_t>(k)] / janssen, 1.0, 0.15) << "z " << z;
            ++checked;
        }
        if (z < c + dz) bottomRatio = sv[static_cast<std::size_t>(k)] / (rhoB * g * h);
    }
    EXPECT_GT(checked, 10);
    EXPECT_LT(bottomRatio, 0.75) << "the walls must hold a good part of the weight";
}
