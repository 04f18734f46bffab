// ctest-label: unit
// Screen partition curves (functions/PartitionCurve, functions/Partition): a record of what
// two outlets removed, made to follow Whiten's curve (alpha 3, d50c 5 mm, C 0.9: a tenth of
// the fines bypass to the oversize), gives back that curve's d25, d50, d75 and Ep, and the fit
// gives back its parameters; the efficiencies against an aperture are those of the record.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "creation/Outlet.hpp"
#include "functions/FunctionObjectTable.hpp"
#include "functions/PartitionCurve.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

using namespace dem;
namespace fs = std::filesystem;

namespace {

WhitenCurve known() {
    WhitenCurve w;
    w.alpha = 3.0, w.d50c = 0.005, w.c = 0.9;
    return w;
}

/// where the known curve has partition `fraction` (it rises monotonically): bisection
double knownSize(double fraction) {
    double lo = 1e-5, hi = 0.05;
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (known().partition(mid) < fraction ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

TEST(PartitionCurve, FitGivesBackWhitensParameters) {
    PartitionCurve p;
    for (int k = 0; k < 30; ++k) {
        const double d = 0.001 + 0.0004 * k;
        p.size.push_back(d);
        p.over.push_back(known().partition(d) * (1.0 + k)); // feed masses that differ
        p.under.push_back((1.0 - known().partition(d)) * (1.0 + k));
    }
    const WhitenCurve w = fitWhiten(p);
    ASSERT_TRUE(w.fitted);
    EXPECT_NEAR(w.alpha, 3.0, 1e-6);
    EXPECT_NEAR(w.d50c, 0.005, 1e-9);
    EXPECT_NEAR(w.c, 0.9, 1e-7);
    EXPECT_LT(w.rms, 1e-8);
    // classes 0.4 mm apart: linear interpolation reads the cut within 0.5 %
    EXPECT_NEAR(p.sizeAt(0.5), knownSize(0.5), 0.005 * knownSize(0.5));
    EXPECT_TRUE(std::isnan(p.sizeAt(1.01)));
    EXPECT_TRUE(std::isnan(p.sizeAt(0.05))); // the finest class is at 0.11 already
}

TEST(Partition, OutletRecordGivesItsCutAndProbableError) {
    // 40 classes of 0.25 mm from 1 to 11 mm (edges 1.125 .. 10.625 mm), 400 beads each, of the
    // class's middle diameter; round(P N) of them put where the oversize outlet takes them
    auto s = demtest::makeSim(2650.0);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
    std::string edges;
    for (int k = 1; k < 40; ++k)
        edges += (k > 1 ? ", " : "") + std::to_string(0.001 + 0.00025 * k - 0.000125);
    const int perClass = 400;
    double fine = 0, fineUnder = 0, coarse = 0, coarseOver = 0;
    const double aperture = 0.0045;
    int id = 0;
    for (int k = 0; k < 40; ++k) {
        const double d = 0.001 + 0.00025 * k;
        const int nOver = static_cast<int>(std::lround(known().partition(d) * perClass));
        const double m = 2650.0 * kPi / 6 * d * d * d;
        for (int n = 0; n < perClass; ++n) {
            const bool over = n < nOver;
            // a lattice 12 mm apart, the oversize at x < 1 m, the undersize beyond 2 m
            const Vec3 x((over ? 0.0 : 2.0) + 0.012 * (n % 20), 0.012 * (n / 20), 0.012 * k);
            s->particles.addSphere(id++, 0, 0.5 * d, 2650.0, x);
            (d < aperture ? fine : coarse) += m;
            if (d < aperture && !over) fineUnder += m;
            if (d >= aperture && over) coarseOver += m;
        }
    }
    OutletSpec o;
    o.region = std::make_shared<Region>(Region::box(Vec3(-1, -1, -1), Vec3(1, 1, 1)));
    s->exchanges.push_back(std::make_unique<Outlet>("overflow", o));
    o.region = std::make_shared<Region>(Region::box(Vec3(1.5, -1, -1), Vec3(3, 1, 1)));
    s->exchanges.push_back(std::make_unique<Outlet>("underflow", o));
    s->dt = 1e-5;
    s->skin = 0.001;
    s->initialise();
    auto f = makeFunctionObject(
        "screen", Dict(YAML::Load("{type: partition, oversize: [overflow], undersize: "
                                  "[underflow], aperture: 0.0045, sizeClasses: [" +
                                  edges + "]}"),
                       "test.yaml", "functions.screen"));
    const fs::path dir = demtest::freshDir("partition_record");
    demtest::runWithFunction(*s, *f, dir, 2e-5);
    ASSERT_EQ(s->particles.size(), 0u); // all taken out at the first step
    // d25 d50 d75 Ep imperfection alpha d50c C rms undersizeRecovery oversizeRecovery efficiency
    const auto rows = demtest::readRows(dir / "postProcessing/screen/0/summary.dat");
    ASSERT_EQ(rows.size(), 1u);
    const std::vector<double>& r = rows[0];
    ASSERT_EQ(r.size(), 12u);
    // rounding to whole beads moves a class's partition by up to 1/800; the classes are fine
    for (int q = 0; q < 3; ++q) {
        const double want = knownSize(0.25 * (q + 1));
        EXPECT_NEAR(r[static_cast<std::size_t>(q)], want, 0.005 * want) << "d" << 25 * (q + 1);
    }
    const double ep = 0.5 * (knownSize(0.75) - knownSize(0.25));
    EXPECT_NEAR(r[3], ep, 0.02 * ep);
    EXPECT_NEAR(r[5], 3.0, 0.05);
    EXPECT_NEAR(r[6], 0.005, 0.005 * 0.005);
    EXPECT_NEAR(r[7], 0.9, 0.005);
    EXPECT_NEAR(r[9], fineUnder / fine, 1e-9);
    EXPECT_NEAR(r[10], coarseOver / coarse, 1e-9);
    EXPECT_NEAR(r[11], fineUnder / fine * coarseOver / coarse, 1e-9);
}

TEST(Partition, BadInputNamesTheKey) {
    auto make = [](const std::string& yaml) {
        return makeFunctionObject("screen",
                                  Dict(YAML::Load(yaml), "test.yaml", "functions.screen"));
    };
    EXPECT_THROW(make("{type: partition, oversize: [a], undersize: [b], sizeClasses: [0.1]}"),
                 CaseError);
    EXPECT_THROW(make("{type: partition, oversize: [a], sizeClasses: [0.1, 0.2, 0.3]}"), CaseError);
    auto s = demtest::makeSim();
    auto f = make("{type: partition, oversize: [a], undersize: [b], sizeClasses: [1, 2, 3]}");
    EXPECT_THROW(f->start(*s, demtest::freshDir("partition_bad")), CaseError);
}
