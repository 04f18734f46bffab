// ctest-label: unit
// tools/demPlot turns an OpenFOAM-style .dat file into a PNG, and fails clearly on a missing
// file or column. Needs Debian's /usr/bin/python3 with python3-matplotlib: fails without it,
// or skips under DEM_ALLOW_MISSING=1.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

const std::string kDemPlot = std::string(DEM_SOURCE_DIR) + "/tools/demPlot";

using demtest::readText;
const auto& q = demtest::shellQuote;
const auto& sh = demtest::shell;

bool isPng(const fs::path& p) {
    static const std::string sig("\x89PNG\r\n\x1a\n", 8);
    const std::string d = readText(p);
    return d.size() > 100 && d.compare(0, 8, sig) == 0;
}

/// An energy.dat-like file: time and five columns of different sizes.
fs::path writeDat(const fs::path& dir) {
    const fs::path f = dir / "energy.dat";
    std::ofstream o(f);
    o << "# time kinetic potential total contacts meanOverlapPct\n";
    for (int k = 0; k <= 50; ++k) {
        const double t = 0.01 * k;
        o << t << " " << 0.5 * t * t << " " << 1.0 - 0.5 * t * t << " " << 1.0 << " " << 3 * k
          << " " << 0.2 + 0.01 * std::sin(t) << "\n";
    }
    o << "0.51 0.1"; // a row still being written: skipped
    return f;
}

class DemPlot : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(fs::exists(kDemPlot)) << kDemPlot;
        DEM_REQUIRE(sh("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0,
                    "/usr/bin/python3 has no matplotlib (apt-get install python3-matplotlib)");
    }
};

} // namespace

TEST_F(DemPlot, AllColumnsToPng) {
    const fs::path dir = demtest::freshDir("demplot_all");
    const fs::path dat = writeDat(dir);
    ASSERT_EQ(sh(q(kDemPlot) + " " + q(dat.string()) + " > " + q((dir / "log").string()) + " 2>&1"),
              0)
        << readText(dir / "log");
    EXPECT_TRUE(isPng(dir / "energy.png")) << "default output is FILE.png next to FILE.dat";
    EXPECT_NE(readText(dir / "log").find("skipped 1 row"), std::string::npos)
        << readText(dir / "log");
}

TEST_F(DemPlot, ChosenColumnsLogScaleNamedOutput) {
    const fs::path dir = demtest::freshDir("demplot_cols");
    const fs::path dat = writeDat(dir);
    const fs::path png = dir / "out";
    fs::create_directories(png);
    for (const std::string& args :
         {std::string("-x time -y kinetic total --logy"), std::string("-y 2 -y potential"),
          std::string("-y kinetic contacts --layout separate"),
          std::string("-y kinetic total --logx --logy --layout separate")}) {
        const fs::path out = png / "p.png";
        fs::remove(out);
        ASSERT_EQ(sh(q(kDemPlot) + " " + q(dat.string()) + " " + args + " -o " + q(out.string()) +
                     " > " + q((dir / "log").string()) + " 2>&1"),
                  0)
            << args << ": " << readText(dir / "log");
        EXPECT_TRUE(isPng(out)) << args;
    }
}

TEST_F(DemPlot, ClearErrors) {
    const fs::path dir = demtest::freshDir("demplot_err");
    const fs::path dat = writeDat(dir);
    const std::string log = q((dir / "log").string());

    EXPECT_NE(sh(q(kDemPlot) + " " + q((dir / "missing.dat").string()) + " > " + log + " 2>&1"), 0);
    EXPECT_NE(readText(dir / "log").find("missing.dat: no such file"), std::string::npos)
        << readText(dir / "log");

    EXPECT_NE(sh(q(kDemPlot) + " " + q(dat.string()) + " -y nosuch > " + log + " 2>&1"), 0);
    const std::string msg = readText(dir / "log");
    EXPECT_NE(msg.find("no column 'nosuch'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("kinetic potential total"), std::string::npos)
        << "lists the columns: " << msg;

    EXPECT_NE(sh(q(kDemPlot) + " " + q(dat.string()) + " -x 99 > " + log + " 2>&1"), 0);
    EXPECT_FALSE(fs::exists(dir / "energy.png"));
}
