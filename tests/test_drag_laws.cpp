// Drag laws (coupling/models), each against its published formula and the limits it must meet:
// Stokes for a lone sphere at small Re, Ergun's pressure drop for Gidaspow's dense branch,
// Carman-Kozeny for Koch-Hill's dense Stokes limit, the standard drag curve for
// Schiller-Naumann; and selection by name. Each law comes from the table by its name (its class
// is private to its file).
#include "DragLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

using namespace demfoam;

namespace {

DragInput water(double d, double slip, double eps = 1.0) {
    DragInput in;
    in.voidFraction = eps;
    in.diameter = d;
    in.slip = slip;
    in.rho = 1000.0;
    in.mu = 1e-3;
    return in;
}

/// Pressure gradient of a fixed bed (Ergun 1952) at superficial velocity Us, Pa/m.
double ergunGradient(double eps, double d, double Us, double rho, double mu) {
    const double phi = 1.0 - eps;
    return 150.0 * mu * phi * phi * Us / (eps * eps * eps * d * d) +
           1.75 * rho * phi * Us * Us / (eps * eps * eps * d);
}

/// The bed's pressure gradient that a law gives in a fixed bed with the -eps grad p momentum
/// equation: the fluid's drag per unit volume, n K u, balances eps (-dp/dx), with u = Us / eps
/// the interstitial velocity and n = phi / V_p particles per unit volume.
double bedGradient(const DragLaw& law, double eps, double d, double Us, double rho, double mu) {
    DragInput in;
    in.voidFraction = eps, in.diameter = d, in.slip = Us / eps, in.rho = rho, in.mu = mu;
    const double n = (1.0 - eps) / (M_PI / 6.0 * d * d * d);
    return n * law.coefficient(in) * in.slip / eps;
}

} // namespace

TEST(DragLaws, EveryLawMeetsStokesForALoneSphereAtSmallRe) {
    const DragInput in = water(1e-4, 1e-9); // Re = 1e-7
    const double stokes = 3.0 * M_PI * in.mu * in.diameter;
    for (const auto& [name, make] : dragLawTable()) {
        const double K = make()->coefficient(in);
        // Di Felice's Cd = (0.63 + 4.8/sqrt(Re))^2 tends to 23.04/Re, not 24/Re
        const double expected = name == "DiFelice" ? stokes * 23.04 / 24.0 : stokes;
        EXPECT_NEAR(K, expected, 1e-3 * expected) << name;
        // and at exactly zero slip, finite and the same
        EXPECT_NEAR(make()->coefficient(water(1e-4, 0.0)), expected, 1e-3 * expected) << name;
    }
}

TEST(DragLaws, SchillerNaumannFollowsTheStandardDragCurve) {
    // Cd of a sphere: 24/Re (1 + 0.15 Re^0.687); the standard drag curve's tabulated values
    // (e.g. Clift, Grace and Weber 1978) are 4.15 at Re 10 and 1.09 at Re 100, within the
    // fit's few per cent
    EXPECT_NEAR(schillerNaumannCd(10.0), 4.15, 0.05 * 4.15);
    EXPECT_NEAR(schillerNaumannCd(100.0), 1.09, 0.05 * 1.09);
    EXPECT_DOUBLE_EQ(schillerNaumannCd(2000.0), 0.44);
    // K = 1/2 rho Cd A |u - v| at Re = 100
    const std::unique_ptr<DragLaw> law = makeDragLaw("SchillerNaumann");
    const DragInput in = water(1e-3, 0.1);
    const double cd = 24.0 / 100.0 * (1.0 + 0.15 * std::pow(100.0, 0.687));
    EXPECT_NEAR(law->coefficient(in), 0.5 * 1000.0 * cd * M_PI / 4.0 * 1e-6 * 0.1, 1e-12);
    // crowding does not change it
    EXPECT_DOUBLE_EQ(law->coefficient(water(1e-3, 0.1, 0.5)), law->coefficient(in));
}

TEST(DragLaws, GidaspowGivesErgunsPressureDropInAFixedBed) {
    const std::unique_ptr<DragLaw> law = makeDragLaw("Gidaspow");
    for (const double eps : {0.36, 0.45, 0.6, 0.75})
        for (const double Us : {1e-4, 1e-2, 0.3}) {
            const double g = bedGradient(*law, eps, 1e-3, Us, 1000.0, 1e-3);
            const double e = ergunGradient(eps, 1e-3, Us, 1000.0, 1e-3);
            EXPECT_NEAR(g, e, 1e-10 * e) << "eps " << eps << " Us " << Us;
        }
}

TEST(DragLaws, GidaspowDiluteBranchIsWenYu) {
    const std::unique_ptr<DragLaw> law = makeDragLaw("Gidaspow");
    const double eps = 0.9, d = 1e-3, slip = 0.05;
    const DragInput in = water(d, slip, eps);
    const double Re = eps * 1000.0 * slip * d / 1e-3; // 45
    const double cd = 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687));
    const double beta = 0.75 * cd * eps * (1 - eps) * 1000.0 * slip / d * std::pow(eps, -2.65);
    EXPECT_NEAR(law->coefficient(in), beta * M_PI / 6.0 * d * d * d / (1 - eps), 1e-12);
}

TEST(DragLaws, DiFeliceMatchesItsFormula) {
    const std::unique_ptr<DragLaw> law = makeDragLaw("DiFelice");
    const double eps = 0.7, d = 2e-3, slip = 0.04;
    const double Re = eps * 1000.0 * slip * d / 1e-3; // 56
    const double cd = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
    const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(Re), 2) / 2.0);
    const double F = 0.5 * 1000.0 * cd * M_PI / 4.0 * d * d * slip * slip * std::pow(eps, 2 - chi);
    EXPECT_NEAR(law->coefficient(water(d, slip, eps)) * slip, F, 1e-12 * F);
    // crowding raises the drag (chi > 2 for every Re)
    EXPECT_GT(law->coefficient(water(d, slip, 0.5)), law->coefficient(water(d, slip, 0.9)));
}

TEST(DragLaws, KochHillDenseStokesLimitIsCarmanKozeny) {
    // phi >= 0.4: F0 = 10 phi / eps^3, so the fixed-bed gradient at Re -> 0 is
    // 180 mu phi^2 Us / (eps^3 d^2), Carman-Kozeny's
    const std::unique_ptr<DragLaw> law = makeDragLaw("KochHill");
    for (const double eps : {0.4, 0.5, 0.6}) {
        const double Us = 1e-7, d = 1e-3, phi = 1 - eps;
        const double g = bedGradient(*law, eps, d, Us, 1000.0, 1e-3);
        const double ck = 180.0 * 1e-3 * phi * phi * Us / (eps * eps * eps * d * d);
        EXPECT_NEAR(g, ck, 1e-5 * ck) << eps;
    }
    // and it grows with Re through F3
    EXPECT_GT(law->coefficient(water(1e-3, 0.1, 0.6)), law->coefficient(water(1e-3, 0.001, 0.6)));
}

TEST(DragLaws, BeetstraMatchesItsFormula) {
    const std::unique_ptr<DragLaw> law = makeDragLaw("Beetstra");
    const double eps = 0.6, phi = 0.4, d = 1e-3, slip = 0.02;
    const double Re = eps * 1000.0 * slip * d / 1e-3; // 12
    const double f = 10 * phi / (eps * eps) + eps * eps * (1 + 1.5 * std::sqrt(phi)) +
                     0.413 * Re / (24 * eps * eps) *
                         (1 / eps + 3 * eps * phi + 8.4 * std::pow(Re, -0.343)) /
                         (1 + std::pow(10.0, 3 * phi) * std::pow(Re, -(1 + 4 * phi) / 2));
    EXPECT_NEAR(law->coefficient(water(d, slip, eps)), 3 * M_PI * 1e-3 * d * eps * f, 1e-15);
    // a dense bed at small Re: Carman-Kozeny's 180 mu phi^2 Us / (eps^3 d^2) (the 10 phi / eps^2
    // term) to the few per cent of the dilute correction
    const double g = bedGradient(*law, 0.45, d, 1e-6, 1000.0, 1e-3);
    const double ck = 180.0 * 1e-3 * 0.55 * 0.55 * 1e-6 / (std::pow(0.45, 3) * d * d);
    EXPECT_NEAR(g, ck, 0.03 * ck);
}

TEST(DragLaws, LawsAreChosenByName) {
    for (const auto& [name, make] : dragLawTable())
        EXPECT_EQ(makeDragLaw(name)->name(), name);
    try {
        makeDragLaw("Stokes");
        FAIL() << "an unknown law was made";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'Stokes'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("DiFelice, Gidaspow, KochHill, Beetstra"),
                  std::string::npos)
            << e.what();
    }
}
