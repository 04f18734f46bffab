// ctest-label: cases
// cases/columnCollapse, short: two of the study's columns, nominal a = 0.5 and 3 (617 and
// 3702 glass beads of 3 mm, L0 = 15 beads, frictionless side walls), written by the study's
// makeColumn.py and read by its collapse.py. Against the published scalings:
// - a = 0.5 keeps its top: the final height equals H0 to 3 % (Lube et al. 2005, Lajeunesse et
//   al. 2005: below a ~ 0.7 the collapse only cuts the column's corner); a bed that creeps
//   (no friction, a lost contact history) flattens it;
// - each run-out within the experiments' band, from Lube et al. (2005: 1.2 a below 2.3,
//   1.9 a^(2/3) above) to Sarlin et al. (2021, quasi-2D glass beads, a fast gate: 1.85 a below
//   3, 2.67 a^(2/3) above), widened by 15 % (the study: 0.73 and 6.06 against 0.73-1.13 and
//   4.26-5.97); perfect spheres without rolling resistance run out to 1.26 and 7.53, beyond
//   it, as in Staron & Hinch's 2D DEM (2.5 a, 3.25 a^0.7);
// - the final height at a = 3 within 10 % of the band from Lajeunesse et al. (2005: a^(1/3)
//   scaled at a = 0.7) to Lube et al. (a^0.4) (the study: 1.23 against 1.18-1.62; perfect
//   spheres flatten it to 0.91);
// - the collapse stops within 2.5-5 sqrt(H0/g) of the release (Lube: about 3);
// - the contacts' friction (sliding and rolling) dissipates most of the energy lost, the dashpots
//   the rest, friction's share larger for the taller column (Utili et al. 2015; the study:
//   62-71 % against 29-38 %); and, as a check of the books, the potential energy lost all
//   dissipated (to 5 %) once the deposit rests.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;

namespace {

const fs::path kCase = fs::path(DEM_SOURCE_DIR) / "cases/columnCollapse";

fs::path runColumn(const fs::path& root, const std::string& a) {
    const fs::path run = root / ("a" + a);
    demtest::runPython(kCase / "makeColumn.py", {a, run.string()});
    demtest::runDemRun(run, 2);
    return run;
}

} // namespace

TEST(ColumnCollapseCase, RunOutAndHeightFollowTheScalings) {
    const fs::path root = demtest::freshDir("case_columnCollapse");
    // one after the other on both cores: side by side, the short column (23 s on one core)
    // left the tall one (173 s) alone on its core for most of the test
    const fs::path high = runColumn(root, "3");
    const fs::path low = runColumn(root, "0.5");
    ASSERT_TRUE(demtest::runPython(kCase / "collapse.py", {low.string(), high.string()},
                                   root / "collapse.txt"));
    std::printf("%s", demtest::readText(root / "collapse.txt").c_str());

    // a H0 runout runoutOutermost height stopTime frictionShare dampingShare rollingShare
    // dissipatedOverLost beads narrow
    const auto rows = demtest::readRows(root / "collapse.dat");
    ASSERT_EQ(rows.size(), 2u);
    const auto& s = rows[0];
    const auto& t = rows[1];
    // the settled columns stand taller than makeColumn.py's solid fraction of 0.58 gives (the
    // study: a = 0.61 and 3.35 for nominal 0.5 and 3); a is measured
    EXPECT_NEAR(s[0], 0.6, 0.1);
    EXPECT_NEAR(t[0], 3.3, 0.4);
    EXPECT_NEAR(s[4], s[0], 0.03 * s[0]) << "a = 0.5 keeps its top";
    const auto lube = [](double a) { return a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0); };
    const auto sarlin = [](double a) { return a < 3 ? 1.85 * a : 2.67 * std::pow(a, 2.0 / 3.0); };
    for (const auto& r : rows) {
        std::printf("a = %.2f: run-out %.2f, experiments %.2f-%.2f\n", r[0], r[2], lube(r[0]),
                    sarlin(r[0]));
        EXPECT_GT(r[2], lube(r[0]) / 1.15) << "a = " << r[0];
        EXPECT_LT(r[2], sarlin(r[0]) * 1.15) << "a = " << r[0];
    }
    const double lajeunesse = std::pow(0.7, 2.0 / 3.0) * std::cbrt(t[0]);
    EXPECT_GT(t[4], 0.9 * lajeunesse) << "final height at a = " << t[0];
    EXPECT_LT(t[4], 1.1 * std::pow(t[0], 0.4)) << "final height at a = " << t[0];
    for (const auto& r : rows) {
        EXPECT_GT(r[5], 2.5) << "a = " << r[0] << ": stopped in sqrt(H0/g)";
        EXPECT_LT(r[5], 5.0) << "a = " << r[0];
        EXPECT_GT(r[6] + r[8], 0.5) << "a = " << r[0] << ": the share friction dissipates";
        EXPECT_GT(r[6] + r[8], r[7]) << "a = " << r[0] << ": friction against the dashpots";
        EXPECT_NEAR(r[9], 1.0, 0.05) << "a = " << r[0] << ": the energy lost is dissipated";
    }
    EXPECT_GT(t[6], s[6]) << "friction's share grows with a";
}
