// ctest-label: validation
// ParaView opens the snapshots: a shortened settlingBox run is checked with
// tools/paraview/checkSnapshots.py under pvbatch (both XDMF readers, every time step, point
// count, vertex cells, the velocity/radius/id arrays) and rendered to a PNG. Without pvbatch,
// xvfb-run or xauth (Debian: paraview python3-paraview xvfb xauth) the tests fail, or skip under
// DEM_ALLOW_MISSING=1.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using demtest::readText;
const auto& q = demtest::shellQuote;
const auto& sh = demtest::shell;

bool have(const char* tool) {
    return sh(std::string("command -v ") + tool + " >/dev/null 2>&1") == 0;
}

bool haveParaView() {
    return have("pvbatch") && have("xvfb-run") && have("xauth");
}
const char* const kNeedsParaView =
    "needs pvbatch, xvfb-run and xauth (apt-get install paraview python3-paraview xvfb xauth)";

/// Replaces the number after the first `key` in `text` by `value`.
bool replaceValue(std::string& text, const std::string& key, const std::string& value) {
    const auto k = text.find(key);
    if (k == std::string::npos) return false;
    auto b = k + key.size();
    while (b < text.size() && text[b] == ' ')
        ++b;
    auto e = b;
    while (e < text.size() && std::string("+-.0123456789eE").find(text[e]) != std::string::npos)
        ++e;
    if (e == b) return false;
    text.replace(b, e - b, value);
    return true;
}

/// Runs a tools/paraview script under pvbatch and Xvfb with `args`; returns its exit code and
/// puts what it printed in `out`. pvbatch under Xvfb now and then dies in the X/GL layer before
/// or after the script ran (seen under load); such a crash says nothing about our files, so it
/// is tried once more. A real failure of the check prints "<tag>: FAIL" and is not retried.
int pvbatch(const std::string& script, const std::string& args, const fs::path& log,
            const std::string& tag, std::string& out) {
    const std::string cmd = "timeout 600 xvfb-run -a pvbatch " +
                            q(std::string(DEM_SOURCE_DIR) + "/tools/paraview/" + script) + " " +
                            args + " > " + q(log.string()) + " 2>&1";
    int rc = sh(cmd);
    out = readText(log);
    if (rc != 0 && out.find(tag + ": FAIL") == std::string::npos) {
        rc = sh(cmd);
        out = readText(log);
    }
    return rc;
}

} // namespace

TEST(ParaView, OpensAndRendersSettlingBoxSnapshots) {
    DEM_REQUIRE(haveParaView(), kNeedsParaView);

    // the tutorial, shortened to 0.05 s with a snapshot every 0.01 s
    const fs::path dir = demtest::freshDir("paraview_settlingBox");
    std::string yaml = readText(fs::path(DEM_SOURCE_DIR) / "tutorials/dry/settlingBox/dem.yaml");
    ASSERT_FALSE(yaml.empty());
    ASSERT_TRUE(replaceValue(yaml, "endTime:", "0.05")) << "tutorial has no 'endTime: <number>'";
    ASSERT_TRUE(replaceValue(yaml, "particles: {interval:", "0.01"))
        << "tutorial has no 'particles: {interval: <number>}'";
    std::ofstream(dir / "dem.yaml") << yaml;

    const std::string log = q((dir / "log.txt").string());
    ASSERT_EQ(sh(q(DEM_RUN_EXE) + " " + q(dir.string()) + " -quiet > " + log + " 2>&1"), 0)
        << readText(dir / "log.txt");

    const fs::path png = dir / "snapshots.png";
    std::string out;
    const int rc = pvbatch("checkSnapshots.py", q(dir.string()) + " " + q(png.string()),
                           dir / "pvbatch.txt", "checkSnapshots", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("checkSnapshots: OK"), std::string::npos) << out;
    EXPECT_NE(out.find("XDMF Reader: 6 time steps"), std::string::npos) << out;
    EXPECT_NE(out.find("Xdmf3ReaderS: 6 time steps"), std::string::npos) << out;

    const std::string img = readText(png);
    ASSERT_GT(img.size(), 8u) << "no picture " << png;
    EXPECT_EQ(img.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)), 0) << "not a PNG";
    // a white frame with only the colour bar compresses to a few kB; ~1200 shaded spheres do not
    EXPECT_GT(img.size(), 30000u) << "the picture looks empty";
}

TEST(ParaView, OpensCompactSnapshots) {
    DEM_REQUIRE(haveParaView(), kNeedsParaView);

    // single precision, compressed, three fields of the eleven (position and radius come
    // always): both XDMF readers must still see every step, the points and the arrays
    const fs::path dir = demtest::freshDir("paraview_compact");
    std::string yaml = readText(fs::path(DEM_SOURCE_DIR) / "tutorials/dry/settlingBox/dem.yaml");
    ASSERT_TRUE(replaceValue(yaml, "endTime:", "0.02"));
    const std::string from = "particles: {interval: 0.02}";
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << "tutorial has no '" << from << "'";
    yaml.replace(at, from.size(),
                 "particles: {interval: 0.01, precision: single, compression: 6, "
                 "fields: [velocity, id]}");
    std::ofstream(dir / "dem.yaml") << yaml;
    const std::string log = q((dir / "log.txt").string());
    ASSERT_EQ(sh(q(DEM_RUN_EXE) + " " + q(dir.string()) + " -quiet > " + log + " 2>&1"), 0)
        << readText(dir / "log.txt");

    std::string out;
    const int rc =
        pvbatch("checkSnapshots.py", q(dir.string()) + " " + q((dir / "compact.png").string()),
                dir / "pvbatch.txt", "checkSnapshots", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("checkSnapshots: OK"), std::string::npos) << out;
    EXPECT_NE(out.find("XDMF Reader: 3 time steps"), std::string::npos) << out;
    EXPECT_NE(out.find("Xdmf3ReaderS: 3 time steps"), std::string::npos) << out;
}

TEST(ParaView, OpensAndRendersMillLinerStresses) {
    DEM_REQUIRE(haveParaView(), kNeedsParaView);
    // the ball-mill tutorial, shortened to 0.3 s with a wallStresses record every 0.1 s
    const fs::path dir = demtest::freshDir("paraview_ballMill");
    const fs::path tut = fs::path(DEM_SOURCE_DIR) / "tutorials/dry/ballMill";
    std::string yaml = readText(tut / "dem.yaml");
    ASSERT_TRUE(replaceValue(yaml, "endTime:", "0.3"));
    ASSERT_TRUE(replaceValue(yaml, "type: wallStresses, interval:", "0.1"))
        << "tutorial has no 'type: wallStresses, interval: <number>'";
    ASSERT_TRUE(replaceValue(yaml, "particles: {interval:", "1"));
    // the liner wear from the start, a record every 0.1 s, the surface moving every 0.1 s
    ASSERT_TRUE(replaceValue(yaml, "type: wear\n    interval: 0.5\n    timeStart:", "0"))
        << "tutorial has no 'type: wear / interval: 0.5 / timeStart: <number>'";
    ASSERT_TRUE(replaceValue(yaml, "type: wear\n    interval:", "0.1"));
    ASSERT_TRUE(replaceValue(yaml, "evolve: {interval:", "0.1"));
    std::ofstream(dir / "dem.yaml") << yaml;
    fs::create_directories(dir / "constant");
    const std::string log = q((dir / "log.txt").string());
    ASSERT_EQ(sh(q(DEM_RUN_EXE) + " " + q(dir.string()) + " -quiet > " + log + " 2>&1"), 0)
        << readText(dir / "log.txt");

    const fs::path png = dir / "liner.png";
    std::string out;
    const int rc =
        pvbatch("wallStresses.py",
                q((dir / "postProcessing/liner/0/mill.xdmf").string()) + " " + q(png.string()) +
                    " --field impactPower --clip 0 -0.045 0 0 1 0 --camera 0.15 -0.9 0.25",
                dir / "pvbatch.txt", "wallStresses", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("wallStresses: OK"), std::string::npos) << out;
    EXPECT_NE(out.find("XDMF Reader: 3 time steps"), std::string::npos) << out;
    EXPECT_NE(out.find("Xdmf3ReaderS: 3 time steps"), std::string::npos) << out;
    // the charge rubs and hits the liner: the mean impact power over the shell is positive
    const auto k = out.find("impactPower area-weighted mean ");
    ASSERT_NE(k, std::string::npos) << out;
    EXPECT_GT(std::stod(out.substr(k + 31)), 0.0) << out;
    EXPECT_GT(fs::file_size(png), 30000u) << "the picture looks empty";

    // the worn liner: the same surface records, with the wear's fields
    const fs::path worn = dir / "wear.png";
    const int rw = pvbatch("wallStresses.py",
                           q((dir / "postProcessing/wear/0/mill.xdmf").string()) + " " +
                               q(worn.string()) + " --field depth",
                           dir / "pvbatch_wear.txt", "wallStresses", out);
    EXPECT_EQ(rw, 0) << out;
    EXPECT_NE(out.find("XDMF Reader: 4 time steps"), std::string::npos) << out;
    EXPECT_NE(out.find("Xdmf3ReaderS: 4 time steps"), std::string::npos) << out;
    const auto d = out.find("depth area-weighted mean ");
    ASSERT_NE(d, std::string::npos) << out;
    EXPECT_GT(std::stod(out.substr(d + 25)), 0.0) << out; // the charge wore the liner
}

TEST(ParaView, OpensAndRendersCoarseGrainedFields) {
    DEM_REQUIRE(haveParaView(), kNeedsParaView);
    // the settling box, shortened to 0.05 s, with coarse-grained fields over its fill region
    // (all the beads stay inside it): two records of ten samples
    const fs::path dir = demtest::freshDir("paraview_coarseGraining");
    std::string yaml = readText(fs::path(DEM_SOURCE_DIR) / "tutorials/dry/settlingBox/dem.yaml");
    ASSERT_TRUE(replaceValue(yaml, "endTime:", "0.05")) << "tutorial has no 'endTime: <number>'";
    yaml += "\n  fields: {type: coarseGraining, interval: 0.025, sampleInterval: 0.0025, width: "
            "0.008, grid: {type: box, min: [0, 0, 0], max: [0.04, 0.04, 0.1], divisions: [8, 8, "
            "20]}}\n";
    std::ofstream(dir / "dem.yaml") << yaml;
    const std::string log = q((dir / "log.txt").string());
    ASSERT_EQ(sh(q(DEM_RUN_EXE) + " " + q(dir.string()) + " -quiet > " + log + " 2>&1"), 0)
        << readText(dir / "log.txt");

    const fs::path png = dir / "fields.png";
    std::string out;
    const int rc = pvbatch("coarseGraining.py",
                           q((dir / "postProcessing/fields/0/fields.xdmf").string()) + " " +
                               q(png.string()) + " --field density",
                           dir / "pvbatch.txt", "coarseGraining", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("coarseGraining: OK"), std::string::npos) << out;
    EXPECT_NE(out.find("XDMF Reader: 2 time steps, 1280 points"), std::string::npos) << out;
    EXPECT_NE(out.find("Xdmf3ReaderS: 2 time steps, 1280 points"), std::string::npos) << out;
    // the fill: a quarter of the 0.04 x 0.04 x 0.1 m region is glass (2500 kg/m^3), 0.1 kg
    // give or take the last bead; its mean density over the region is a quarter of glass's
    const auto k = out.find("density integral ");
    ASSERT_NE(k, std::string::npos) << out;
    EXPECT_NEAR(std::stod(out.substr(k + 17)), 0.1, 0.002) << out;
    const auto m = out.find("density volume-weighted mean ");
    ASSERT_NE(m, std::string::npos) << out;
    EXPECT_NEAR(std::stod(out.substr(m + 29)), 0.25 * 2500, 0.005 * 2500) << out;
    EXPECT_GT(fs::file_size(png), 20000u) << "the picture looks empty";
}
