// ctest-label: validation
// Shape matters (Cleary 2009, section 3): the shapeHeap tutorial's material, poured as spheres and
// as blocky superquadrics (m = 6, aspect ratios 1 : 0.6 : 0.5) with the same size, density,
// stiffness, damping and friction and no rolling resistance. Run smaller than the tutorial (300
// grains in a slot 3 grains deep, 0.8 s) to fit CI. The blocky heap must stand much steeper;
// its packing is reported beside the spheres' (see the tutorial's README for what we measured).
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

/// The tutorial's case with `from` replaced by `to` for each pair.
std::string edited(std::string text, const std::vector<std::pair<std::string, std::string>>& subs) {
    for (const auto& [from, to] : subs) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "the tutorial no longer has: " << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return text;
}

struct Heap {
    double angle = 0, packing = 0, height = 0;
};

/// Runs the case in a fresh directory and averages heap.dat over t >= tFrom.
Heap runHeap(const std::string& name, const std::string& yaml, double tFrom) {
    const fs::path dir = demtest::freshDir(name);
    std::ofstream(dir / "dem.yaml") << yaml;
    const std::string cmd = std::string(DEM_RUN_EXE) + " " + dir.string() + " -threads 1 > " +
                            (dir / "log.run").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << demtest::readText(dir / "log.run");
    std::istringstream in(demtest::readText(dir / "postProcessing/heap/0/heap.dat"));
    std::string line;
    Heap h;
    int n = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        double t, angle, left, right, height, packing;
        std::istringstream(line) >> t >> angle >> left >> right >> height >> packing;
        if (t < tFrom) continue;
        h.angle += angle, h.packing += packing, h.height += height, ++n;
    }
    EXPECT_GT(n, 2) << "heap.dat of " << name;
    if (n > 0) h.angle /= n, h.packing /= n, h.height /= n;
    const std::string log = demtest::readText(dir / "log.run");
    EXPECT_EQ(log.find("not resolved by the narrow phase"), std::string::npos) << name;
    return h;
}

} // namespace

TEST(ShapeHeap, BlockyGrainsStandSteeperThanSpheres) {
    const std::string base = edited(
        demtest::readText(fs::path(DEM_SOURCE_DIR) / "tutorials/dry/shapeHeap/dem.yaml"),
        {{"endTime: 1.2", "endTime: 0.8"},
         {"count: 600", "count: 300"},
         {"min: [-0.03, 0, 0], max: [0.03, 0.024, 0.24]", "min: [-0.02, 0, 0], max: [0.02, 0.012, 0.3]"},
         {"max: [0.2, 0.024, 0.3]", "max: [0.2, 0.012, 0.4]"},
         {"depth: 0.024", "depth: 0.012"},
         {"particles: {interval: 0.1}", "particles: {interval: 0.4}"}});
    const std::string blockyYaml = edited(
        base, {{"      # SHAPE (Allrun puts the blocky grains' shape block here)",
                "      shape: {type: superquadric, exponent: 6, aspectRatioB: 0.6, "
                "aspectRatioC: 0.5}"}});
    const Heap spheres = runHeap("heap_spheres", base, 0.6);
    const Heap blocky = runHeap("heap_blocky", blockyYaml, 0.6);
    std::printf("heap angle: spheres %.1f deg, blocky %.1f deg; height %.1f vs %.1f mm; "
                "packing %.3f vs %.3f\n",
                spheres.angle, blocky.angle, 1e3 * spheres.height, 1e3 * blocky.height,
                spheres.packing, blocky.packing);
    // measured 5 deg vs 26 deg; the spheres spread to a low mound of a few layers
    EXPECT_GT(blocky.angle, spheres.angle + 10.0);
    EXPECT_GT(blocky.height, 1.3 * spheres.height);
    // packings in the heaps' interiors: both in the range of poured frictional grains
    for (double p : {spheres.packing, blocky.packing}) {
        EXPECT_GT(p, 0.5);
        EXPECT_LT(p, 0.68);
    }
}
