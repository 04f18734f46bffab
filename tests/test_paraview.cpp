// ctest-label: validation
// ParaView opens the snapshots: a shortened settlingBox run is checked with
// tools/paraview/checkSnapshots.py under pvbatch (both XDMF readers, every time step, point
// count, vertex cells, the velocity/radius/id arrays) and rendered to a PNG. Skipped when pvbatch
// or xvfb-run is missing (Debian: paraview python3-paraview xvfb xauth).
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

} // namespace

TEST(ParaView, OpensAndRendersSettlingBoxSnapshots) {
    if (!have("pvbatch") || !have("xvfb-run") || !have("xauth"))
        GTEST_SKIP() << "needs pvbatch, xvfb-run and xauth (apt-get install paraview "
                        "python3-paraview xvfb xauth)";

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
    const std::string script = std::string(DEM_SOURCE_DIR) + "/tools/paraview/checkSnapshots.py";
    const std::string cmd = "timeout 600 xvfb-run -a pvbatch " + q(script) + " " + q(dir.string()) +
                            " " + q(png.string()) + " > " + q((dir / "pvbatch.txt").string()) +
                            " 2>&1";
    int rc = sh(cmd);
    std::string out = readText(dir / "pvbatch.txt");
    // pvbatch under Xvfb now and then dies in the X/GL layer before or after the script ran
    // (seen under load); such a crash says nothing about our files, so try once more. A real
    // failure of the check prints "checkSnapshots: FAIL" and is not retried.
    if (rc != 0 && out.find("checkSnapshots: FAIL") == std::string::npos) {
        rc = sh(cmd);
        out = readText(dir / "pvbatch.txt");
    }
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
