// ctest-label: cases
// cases/drumMixer, short: the 4 rpm drum as the study runs it, but the spheres for one turn
// after the colours are set at 5 s (20 s) and the blocky superquadrics only until 4.5 s,
// one after the other, read by the study's analyse.py. The study's bands (README.md):
// - the flowing charge's dynamic angle from 3 s on: blocks (m = 4, b/a = 0.8, c/a = 0.7) at
//   least 5 degrees steeper than spheres of the same volume (the study: 40.8 against 31.4);
//   a shape contact that fell back to the bounding or the volume sphere would miss it;
// - the spheres' angle within 27-36 degrees (the study 31.4; sliding friction 0.5 and no
//   rolling resistance keep spheres well below the blocks);
// - after one turn, the spheres' Lacey index within 0.55-0.9 (the study: 0.5 at 0.45 turns,
//   0.8 at 1.4): the two halves mix through the flowing layer, neither frozen (0) nor
//   scrambled at once (1).
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kCase = fs::path(DEM_SOURCE_DIR) / "cases/drumMixer";

fs::path runVariant(const fs::path& root, const std::string& name, bool blocks) {
    const fs::path run = root / name;
    fs::create_directories(run);
    std::vector<std::pair<std::string, std::string>> subs = {
        {"endTime: 65", blocks ? "endTime: 4.55" : "endTime: 20.05"}};
    if (blocks)
        subs.push_back({"    end: 1.0\n", "    end: 1.0\n    shape: {type: superquadric, "
                                          "exponent: 4, aspectRatioB: 0.8, aspectRatioC: 0.7}\n"});
    std::ofstream(run / "dem.yaml")
        << demtest::edited(demtest::readText(kCase / "dem.yaml"), subs, "cases/drumMixer/dem.yaml");
    demtest::runDemRun(run, 2);
    return run;
}

/// analysis.dat's rows by run name: angle spread avalanchesPerTurn laceyFinal turnsTo0.5
/// turnsTo0.8 turnsTo0.9 ratePerTurn turns power
std::map<std::string, std::vector<double>> readAnalysis(const fs::path& file) {
    std::map<std::string, std::vector<double>> rows;
    std::istringstream in(demtest::readText(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream cols(line);
        std::string name;
        cols >> name;
        std::vector<double> v;
        std::string x;
        while (cols >> x)
            v.push_back(x == "nan" ? std::nan("") : std::stod(x));
        rows[name] = v;
    }
    return rows;
}

} // namespace

TEST(DrumMixerCase, BlocksFlowSteeperAndSpheresMix) {
    const fs::path root = demtest::freshDir("case_drumMixer");
    // one after the other on both cores: side by side, the spheres (134 s on one core) left
    // the blocks (330 s) alone on theirs for most of the test
    const fs::path block = runVariant(root, "blocks", true);
    const fs::path spheres = runVariant(root, "spheres", false);
    ASSERT_TRUE(demtest::runPython(kCase / "analyse.py",
                                   {"--from", "3", spheres.string(), block.string()},
                                   root / "analysis.txt"));
    std::printf("%s", demtest::readText(root / "analysis.txt").c_str());

    const auto rows = readAnalysis(root / "analysis.dat");
    ASSERT_EQ(rows.count("spheres"), 1u);
    ASSERT_EQ(rows.count("blocks"), 1u);
    const auto& s = rows.at("spheres");
    const auto& b = rows.at("blocks");
    ASSERT_GE(s.size(), 9u);
    ASSERT_GE(b.size(), 9u);
    EXPECT_GT(b[0] - s[0], 5.0) << "blocks " << b[0] << " deg, spheres " << s[0] << " deg";
    EXPECT_GT(s[0], 27.0);
    EXPECT_LT(s[0], 36.0);
    EXPECT_NEAR(s[8], 1.0, 0.05) << "the spheres ran one turn after the labels";
    EXPECT_GT(s[3], 0.55) << "Lacey index after one turn";
    EXPECT_LT(s[3], 0.90) << "Lacey index after one turn";
}
