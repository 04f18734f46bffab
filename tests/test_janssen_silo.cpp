// ctest-label: validation
// Janssen's silo (Janssen 1895; Nedderman, Statics and Kinematics of Granular Materials, ch. 3):
// in a silo of diameter D whose walls hold the grains by a friction mu, the mean vertical
// stress at depth h saturates,
//   sigma_v(h) = rho_b g lambda (1 - exp(-h / lambda)),   lambda = D / (4 mu K),
// instead of growing as the hydrostatic rho_b g h. The friction is mobilised only where the
// grains slide down the wall (a quiet poured bed holds almost nothing by its walls: measured,
// 1 % of its weight), so, as in Janssen's own experiment, the floor is lowered slowly
// (2 mm/s). 2300 beads poured into a 40 mm silo settle; then, while the bed slides down, the
// coarse-grained fields (functions/CoarseGraining) give the bulk density rho_b and the vertical
// stress profile, and the shell's contacts its shear, which Janssen's law sets to
// 2 pi R mu K times the integral of sigma_v over the bed: that fixes mu K, and so lambda,
// without fitting the profile. The profile must then saturate as Janssen's curve and the bottom
// stress fall well short of the hydrostatic. 15 %: Janssen's K is taken constant with depth and
// the stress uniform across the section, which silo measurements and DEM find true to about
// 10 % (measured here: 13 % at most, the curve at most 3 % off at the bottom, where the
// hydrostatic is 2.8 times it). (The bulk K = sigma_rr / sigma_zz and
// the wall's mobilised friction are printed beside it.)
#include "TestSupport.hpp"

#include "functions/CoarseGraining.hpp"
#include "io/Dict.hpp"
#include "motions/TranslationMotion.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace dem;

namespace {
/// The shell's (wall 0) contacts summed: vertical friction and normal force, per step.
struct ShellForces final : ContactObserver {
    double shear = 0.0, normal = 0.0, steps = 0.0;
    bool on = false;
    bool wantsPairContacts() const override { return false; }
    void contacts(const Simulation&, const std::vector<ContactEvent>& events) override {
        if (!on) return;
        steps += 1.0;
        for (const ContactEvent& e : events)
            if (e.wall == 0) shear += e.force.z(), normal += e.normalForce();
    }
};
} // namespace

TEST(JanssenSilo, VerticalStressSaturatesAsJanssenPredicts) {
    const double R = 0.02, g = 9.81;
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -g);
    demtest::setLinearLaw(*s, 2e4, 0.3, 0.5);
    s->walls.push_back(std::make_unique<CylinderWall>("silo", 1, Motion{}, Vec3(0, 0, -0.05),
                                                      Vec3::UnitZ(), R, 0.45, false));
    s->walls.push_back(std::make_unique<PlaneWall>(
        "floor", 1, translationMotion(Vec3::Zero(), Vec3(0, 0, -0.002), 0.4), Vec3::Zero(),
        Vec3::UnitZ()));
    const auto dir = demtest::freshDir("janssen");
    std::ofstream(dir / "fill.yaml") << "d: {distribution: uniform, min: 0.0035, max: 0.0045}\n"
                                        "r: {type: cylinder, base: [0, 0, 0.0], axis: [0, 0, 1], "
                                        "radius: 0.0195, length: 0.3}\n";
    const Dict fill = Dict::load((dir / "fill.yaml").string());
    FillRequest req;
    req.region = Region::read(fill.sub("r"));
    req.sizes = SizeDistribution::read(fill.sub("d"));
    req.density = 2500.0;
    req.count = 2300;
    std::mt19937_64 rng(4);
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.0005;
    s->initialise();
    ShellForces shell;
    s->addObserver(&shell);
    while (s->time() < 0.5) // settle, then slide down with the floor for 0.1 s
        s->step();
    double top = 0.0, bottom = 1.0;
    for (std::size_t k = 0; k < s->particles.size(); ++k) {
        top = std::max(top, s->particles.x[k].z());
        bottom = std::min(bottom, s->particles.x[k].z());
    }
    const double floorAt = -0.002 * 0.1; // where the floor is now
    // fields over 0.05 s on rings reaching a cutoff beyond the wall and below the floor
    const double c = 0.008, dz = 0.002, z0 = floorAt - c;
    const int nz = static_cast<int>(std::ceil((top + c - z0) / dz));
    char yaml[512];
    std::snprintf(yaml, sizeof yaml,
                  "{type: coarseGraining, interval: 0.05, sampleInterval: 0.001, width: %g, "
                  "grid: {type: cylinder, origin: [0, 0, %.9g], axis: [0, 0, 1], radius: %g, "
                  "length: %.9g, divisions: [14, 24, %d]}}",
                  c, z0, R + c, nz * dz, nz);
    CoarseGrainingFunction f("cg", Dict(YAML::Load(yaml), "test.yaml", "functions.cg"));
    shell.on = true;
    demtest::runWithFunction(*s, f, dir, 0.55);
    const CgFields& r = f.lastRecord();
    const double mu = shell.shear / shell.normal;

    // per layer: the vertical force through the silo's section over its area (the mean
    // vertical stress); in the bulk (a cutoff from the wall, the floor and the top): the
    // density, and sigma_rr and sigma_zz for K
    std::vector<double> sv(static_cast<std::size_t>(nz), 0.0);
    double rhoSum = 0, volSum = 0, srr = 0, szz = 0;
    for (std::size_t p = 0; p < r.points.size(); ++p) {
        const Vec3& x = r.points[p];
        const auto k = static_cast<std::size_t>((x.z() - z0) / dz);
        sv[k] += r.stress[9 * p + 8] * r.volume[p] / dz / (kPi * R * R);
        const double rho = std::hypot(x.x(), x.y());
        if (rho < R - c && x.z() > floorAt + c && x.z() < top - c) {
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
    // Janssen's wall shear is mu K sigma_v at every depth: over the whole bed it is
    // 2 pi R mu K (the integral of sigma_v dh), which gives mu K from the shell's measured
    // shear; the profile's shape (the saturation) is then the law's prediction
    double area = 0.0; // integral of sigma_v over the bed's height
    for (int k = 0; k < nz; ++k) {
        const double z = z0 + (k + 0.5) * dz;
        if (z > floorAt && z < top) area += sv[static_cast<std::size_t>(k)] * dz;
    }
    const double muK = shell.shear / shell.steps / (2 * kPi * R * area);
    const double rhoB = rhoSum / volSum, K = srr / szz, lambda = 2 * R / (4 * muK);
    std::printf("bed %.4f-%.4f m, rho_b %.1f kg/m^3; mobilised wall friction %.3f, bulk K "
                "%.3f (their product %.3f); mu K from the wall shear %.3f, lambda %.4f m\n",
                bottom, top, rhoB, mu, K, mu * K, muK, lambda);
    ASSERT_GT(mu, 0.1) << "the walls hold the sliding bed";
    int checked = 0;
    double bottomRatio = 1.0;
    for (int k = 0; k < nz; ++k) {
        const double z = z0 + (k + 0.5) * dz, h = top - z;
        if (z < floorAt + c || h < 2 * c) continue;
        const double janssen = rhoB * g * lambda * (1.0 - std::exp(-h / lambda));
        const double v = sv[static_cast<std::size_t>(k)];
        std::printf("h %.3f sigma_v %.1f Janssen %.1f hydrostatic %.1f\n", h, v, janssen,
                    rhoB * g * h);
        EXPECT_NEAR(v / janssen, 1.0, 0.15) << "depth " << h;
        ++checked;
        if (z < floorAt + c + dz) bottomRatio = v / (rhoB * g * h);
    }
    EXPECT_GT(checked, 10);
    EXPECT_LT(bottomRatio, 0.75) << "the walls must hold a good part of the weight";
}
