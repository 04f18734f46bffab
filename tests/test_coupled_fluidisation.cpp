// ctest-label: coupled
// A liquid-fluidised bed (cases/fluidisationCurve): 2200 glass spheres of 2 mm on a distributor
// plate, water flowing up at 5, 10, 20 mm/s and then 35, 45, 55 mm/s. While the bed is fixed the
// pressure gradient inside it follows Ergun's equation (5 %); once fluidised the pressure drop
// over it levels off at the bed's buoyant weight per area (5 %). The minimum fluidisation
// velocity where the fixed-bed curve meets that plateau is reported beside Ergun's and Wen and
// Yu's estimates.
#include "CoupledSupport.hpp"

#include <cmath>

namespace fs = std::filesystem;

TEST(CoupledFluidisation, PressureDropFollowsErgunThenLevelsAtTheBedWeight) {
    DEM_REQUIRE_DEMFOAM();
    const double d = 0.002, rho = 1000.0, mu = 1e-3, rhoP = 2500.0, g = 9.81, area = 4e-4;
    const double n = 2200, volume = M_PI / 6.0 * d * d * d;
    const double weightPerArea = n * volume * (rhoP - rho) * g / area; // 339 Pa
    const fs::path dir = demtest::copyCaseAt("cases/fluidisationCurve", "fluidisation");
    ASSERT_TRUE(demtest::packBed(dir));
    ASSERT_TRUE(demtest::meshAndRun(dir));
    const auto drop =
        demtest::readRows(dir / "postProcessing/inletPressure/0/surfaceFieldValue.dat");
    const auto probes = demtest::readRows(dir / "postProcessing/bedPressure/0/p");
    ASSERT_GT(drop.size(), 4000u);

    // fixed: each velocity's last 0.2 s of its 0.4 s
    const double fixedU[3] = {0.005, 0.010, 0.020};
    double eBed = 0.0, dropFixed[3];
    for (int k = 0; k < 3; ++k) {
        const double from = 0.4 * k + 0.2, to = 0.4 * (k + 1);
        const double gradient =
            rho *
            (demtest::windowMean(probes, 1, from, to) - demtest::windowMean(probes, 2, from, to)) /
            0.015;
        char time[16];
        std::snprintf(time, sizeof time, "%g", 0.4 * (k + 1));
        const double e = demtest::layerVoidFraction(dir / time / "voidfraction", 480, 6, 10);
        const double expected = demtest::ergunGradient(e, d, fixedU[k], rho, mu);
        EXPECT_NEAR(gradient, expected, 0.05 * expected) << "U " << fixedU[k] << ", eps " << e;
        dropFixed[k] = rho * demtest::windowMean(drop, 1, from, to);
        eBed += e / 3.0;
        std::printf("U %.3f m/s fixed: gradient %.1f Pa/m, Ergun %.1f (%+.2f %%); drop %.1f Pa\n",
                    fixedU[k], gradient, expected, 100 * (gradient / expected - 1), dropFixed[k]);
    }
    // fluidised: the plateau
    const double fluidU[3] = {0.035, 0.045, 0.055};
    double plateau = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double from = 1.2 + 0.4 * k + 0.2, to = 1.2 + 0.4 * (k + 1);
        const double dp = rho * demtest::windowMean(drop, 1, from, to);
        EXPECT_NEAR(dp, weightPerArea, 0.05 * weightPerArea) << "U " << fluidU[k];
        plateau += dp / 3.0;
        std::printf(
            "U %.3f m/s fluidised: drop %.1f Pa, buoyant weight per area %.1f Pa (%+.2f %%)\n",
            fluidU[k], dp, weightPerArea, 100 * (dp / weightPerArea - 1));
    }
    // the fixed branch, fitted as a U + b U^2 through the three points, meets the plateau at
    // the measured minimum fluidisation velocity
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    for (int k = 0; k < 3; ++k) {
        const double u = fixedU[k];
        s11 += u * u, s12 += u * u * u, s22 += u * u * u * u;
        r1 += u * dropFixed[k], r2 += u * u * dropFixed[k];
    }
    const double det = s11 * s22 - s12 * s12;
    const double a = (r1 * s22 - r2 * s12) / det, b = (s11 * r2 - s12 * r1) / det;
    const double uMf = (-a + std::sqrt(a * a + 4 * b * plateau)) / (2 * b);
    // Ergun's estimate: the bed's fixed gradient equals its buoyant weight per volume
    double lo = 0, hi = 1;
    for (int it = 0; it < 200; ++it) {
        const double u = 0.5 * (lo + hi);
        (demtest::ergunGradient(eBed, d, u, rho, mu) > (1 - eBed) * (rhoP - rho) * g ? hi : lo) = u;
    }
    const double uErgun = 0.5 * (lo + hi);
    const double Ar = rho * (rhoP - rho) * g * d * d * d / (mu * mu);
    const double uWenYu = (std::sqrt(33.7 * 33.7 + 0.0408 * Ar) - 33.7) * mu / (rho * d);
    std::printf("minimum fluidisation: measured %.4f m/s, Ergun (eps %.3f) %.4f m/s, Wen-Yu "
                "%.4f m/s\n",
                uMf, eBed, uErgun, uWenYu);
    EXPECT_GT(uMf, 0.020);
    EXPECT_LT(uMf, 0.035) << "between the last fixed and the first fluidised velocity";
    EXPECT_NEAR(uMf, uErgun, 0.25 * uErgun);
}
