// ctest-label: unit, 2 cores
// N steps + restart + N steps equals 2N steps bit for bit (through the demRun executable).
#include "TestSupport.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

/// shape: empty for spheres, else a fill.shape block in flow style (a mixed bed: the spheres
/// stay and 60 such grains are added)
std::string caseText(double endTime, const std::string& shape = "") {
    std::ostringstream s;
    s << R"(time: {endTime: )" << endTime << R"(, timeStep: 2.0e-5}
materials:
  grain: {density: 2500}
  steel: {density: 7800}
particles:
  - material: grain
    fill:
      region: {type: cylinder, base: [0, 0, 0.002], axis: [0, 0, 1], radius: 0.025, length: 0.016}
      diameter: {distribution: uniform, min: 0.0025, max: 0.0035}
      count: 250
      velocity: [0.1, 0, -0.2]
)" << (shape.empty() ? "" : R"(  - material: grain
    fill:
      region: {type: cylinder, base: [0, 0, 0.002], axis: [0, 0, 1], radius: 0.025, length: 0.016}
      diameter: {distribution: uniform, min: 0.003, max: 0.004}
      count: 60
      seed: 9
      shape: )" + shape + "\n")
      << R"(walls:
  - {name: drum, type: cylinder, material: steel, base: [0, 0, 0], axis: [0, 0, 1],
     radius: 0.03, length: 0.02, motion: {type: rotation, rpm: 60}}
interactions:
  - {between: [grain, grain], model: linearSpringDashpot, stiffness: 2000, restitution: 0.5,
     friction: 0.5, rollingFriction: 0.02}
  - {between: [grain, steel], model: linearSpringDashpot, stiffness: 2000, restitution: 0.5,
     friction: 0.4}
gravity: [0, -9.81, 0]
output:
  particles: {interval: 0.01}
  restart: {interval: 0.02}
  log: {interval: 0.02}
functions:
  energy: {type: energy, interval: 0.002}
)";
    return s.str();
}

void writeCase(const fs::path& dir, double endTime, const std::string& shape = "") {
    std::ofstream(dir / "dem.yaml") << caseText(endTime, shape);
}

int run(const fs::path& dir, const std::string& extra = "") {
    const std::string cmd = std::string(DEM_RUN_EXE) + " " + dir.string() + " " + extra +
                            " -threads 2 > " + (dir / "log.run").string() + " 2>&1";
    return std::system(cmd.c_str());
}

std::vector<char> readDataset(const fs::path& file, const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_GE(f, 0) << file;
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t t = H5Dget_type(d);
    const hsize_t bytes = H5Dget_storage_size(d);
    std::vector<char> buf(bytes);
    if (bytes) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Tclose(t);
    H5Dclose(d);
    H5Fclose(f);
    return buf;
}

fs::path lastSnapshot(const fs::path& dir) {
    fs::path best;
    for (const auto& e : fs::directory_iterator(dir / "particles"))
        if (e.path().extension() == ".h5" && e.path().filename().string()[0] != '.' &&
            e.path() > best)
            best = e.path();
    return best;
}

} // namespace

namespace {

/// Runs the case to 0.08 s at once (in a) and in two halves with a restart (in b).
void splitAndContinuousRuns(const fs::path& a, const fs::path& b, const std::string& shape) {
    writeCase(a, 0.08, shape);
    ASSERT_EQ(run(a), 0);
    writeCase(b, 0.04, shape);
    ASSERT_EQ(run(b), 0);
    writeCase(b, 0.08, shape);
    ASSERT_EQ(run(b, "-restart"), 0);
}

} // namespace

TEST(Restart, SplitRunIsBitIdenticalToContinuousRun) {
    const fs::path a = demtest::freshDir("restart_a"), b = demtest::freshDir("restart_b");
    splitAndContinuousRuns(a, b, "");

    const fs::path fa = lastSnapshot(a), fb = lastSnapshot(b);
    ASSERT_EQ(fa.filename(), fb.filename()) << "runs ended at different steps";
    for (const char* field : {"position", "velocity", "angularVelocity", "orientation", "force",
                              "radius", "id", "type"}) {
        const auto da = readDataset(fa, field), db = readDataset(fb, field);
        ASSERT_FALSE(da.empty());
        EXPECT_TRUE(da == db) << field << " differs after restart";
    }
    // the restarted run reports its time series under postProcessing/energy/<restartTime>/
    EXPECT_TRUE(fs::exists(b / "postProcessing/energy/0.04/energy.dat"));
    // and it really touched: the log's contact counts (every 0.02 s; measured up to 85) were
    // not all zero: the bit-identical restart had contact history to carry
    std::istringstream log(demtest::readText(a / "log.run"));
    std::size_t mostContacts = 0, lines = 0;
    for (std::string word; log >> word;)
        if (word == "contacts") {
            std::size_t n = 0;
            log >> n;
            mostContacts = std::max(mostContacts, n), ++lines;
        }
    EXPECT_GE(lines, 3u) << "log lines with contact counts";
    EXPECT_GT(mostContacts, 20u);
}

TEST(Restart, SuperquadricsContinueBitForBit) {
    // the narrow phase's warm starts (the pairs' last normals) travel in the restart: without
    // them the restarted run converges to the same contacts only to the tolerance
    const fs::path a = demtest::freshDir("restart_sq_a"), b = demtest::freshDir("restart_sq_b");
    splitAndContinuousRuns(a, b,
                           "{type: superquadric, exponent: {distribution: uniform, min: 2, max: "
                           "6}, aspectRatioB: 0.7, aspectRatioC: 0.6}");
    const fs::path fa = lastSnapshot(a), fb = lastSnapshot(b);
    ASSERT_EQ(fa.filename(), fb.filename());
    for (const char* field : {"position", "velocity", "angularVelocity", "orientation", "force",
                              "halfAxes", "exponents"}) {
        const auto da = readDataset(fa, field), db = readDataset(fb, field);
        ASSERT_FALSE(da.empty());
        EXPECT_TRUE(da == db) << field << " differs after restart";
    }
    const std::string log = demtest::readText(a / "log.run");
    EXPECT_NE(log.find("narrow phase"), std::string::npos) << "superquadric pairs met";
    EXPECT_NE(log.find(", 0 unresolved"), std::string::npos) << log;
}

TEST(Restart, MissingRestartIsAClearError) {
    const fs::path d = demtest::freshDir("restart_missing");
    writeCase(d, 0.01);
    const int rc = run(d, "-restart");
    EXPECT_NE(rc, 0);
    std::ifstream log(d / "log.run");
    std::string all((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(all.find("no restart found"), std::string::npos) << all;
}

TEST(Restart, MovingMeshesInletsAndOutletsContinueBitForBit) {
    // the vibrating-screen tutorial (a vibrating mesh deck, an inlet, two outlets), 0.6 s at
    // once and as 0.3 + 0.3 s: the same particles in the same state, and the outlets' records of
    // the two halves together are the continuous run's
    std::string yaml =
        demtest::readText(fs::path(DEM_SOURCE_DIR) / "tutorials/dry/vibratingScreen/dem.yaml");
    auto set = [&](std::string text, const std::string& from, const std::string& to) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    };
    yaml = set(yaml, "restart: {interval: 0.5}", "restart: {interval: 0.3}");
    const fs::path a = demtest::freshDir("restart_mesh_a"), b = demtest::freshDir("restart_mesh_b");
    std::ofstream(a / "dem.yaml") << set(yaml, "endTime: 2.5", "endTime: 0.6");
    ASSERT_EQ(run(a), 0) << demtest::readText(a / "log.run");
    std::ofstream(b / "dem.yaml") << set(yaml, "endTime: 2.5", "endTime: 0.3");
    ASSERT_EQ(run(b), 0) << demtest::readText(b / "log.run");
    std::ofstream(b / "dem.yaml") << set(yaml, "endTime: 2.5", "endTime: 0.6");
    ASSERT_EQ(run(b, "-restart"), 0) << demtest::readText(b / "log.run");

    const fs::path fa = lastSnapshot(a), fb = lastSnapshot(b);
    ASSERT_EQ(fa.filename(), fb.filename());
    for (const char* field : {"position", "velocity", "angularVelocity", "force", "radius", "id"}) {
        const auto da = readDataset(fa, field), db = readDataset(fb, field);
        ASSERT_FALSE(da.empty());
        EXPECT_TRUE(da == db) << field << " differs after restart";
    }
    const std::string whole = demtest::readText(a / "postProcessing/oversize/0/removed.dat");
    std::string first = demtest::readText(b / "postProcessing/oversize/0/removed.dat");
    // the restarted run writes under its start time (the first step at or after 0.3 s)
    std::string second;
    for (const auto& e : fs::directory_iterator(b / "postProcessing/oversize"))
        if (e.path().filename() != "0") second = demtest::readText(e.path() / "removed.dat");
    ASSERT_FALSE(second.empty());
    second = second.substr(second.find('\n') + 1); // its own header
    EXPECT_EQ(first + second, whole) << "removal records of the halves = the continuous run's";
    EXPECT_GT(std::count(whole.begin(), whole.end(), '\n'), 5) << "oversize left in the run";
}

TEST(Restart, WornMillSurfaceContinuesBitForBit) {
    // the drum as a mill mesh with lifters whose surface wears (Archard and Finnie, a million
    // times faster) and moves every 0.01 s: the restart carries the moved vertices, the books
    // and the collisions open at the restart (their impact wear is booked when they end)
    auto worn = [](double endTime) {
        std::string t = caseText(endTime);
        const std::string drum =
            R"(  - {name: drum, type: cylinder, material: steel, base: [0, 0, 0], axis: [0, 0, 1],
     radius: 0.03, length: 0.02, motion: {type: rotation, rpm: 60}})";
        const std::string mill =
            R"(  - {name: drum, type: mill, material: steel, diameter: 0.06, length: 0.02,
     centre: [0, 0, 0.01], axis: [0, 0, 1], lifters: {count: 4, height: 0.004, topWidth: 0.004},
     motion: {type: rotation, rpm: 60}})";
        const auto at = t.find(drum);
        EXPECT_NE(at, std::string::npos);
        t.replace(at, drum.size(), mill);
        t += "  wear: {type: wear, interval: 0.02, archard: {coefficient: 1e-12}, finnie: "
             "{coefficient: 1e-11}, evolve: "
             "{interval: 0.01, acceleration: 1e6}, profile: {point: [0, 0, 0.01], normal: [0, 0, "
             "1]}}\n";
        return t;
    };
    const fs::path a = demtest::freshDir("restart_wear_a"), b = demtest::freshDir("restart_wear_b");
    std::ofstream(a / "dem.yaml") << worn(0.08);
    ASSERT_EQ(run(a), 0) << demtest::readText(a / "log.run");
    std::ofstream(b / "dem.yaml") << worn(0.04);
    ASSERT_EQ(run(b), 0) << demtest::readText(b / "log.run");
    std::ofstream(b / "dem.yaml") << worn(0.08);
    ASSERT_EQ(run(b, "-restart"), 0) << demtest::readText(b / "log.run");
    EXPECT_EQ(demtest::readText(b / "log.run").find("no saved state"), std::string::npos);

    const fs::path fa = lastSnapshot(a), fb = lastSnapshot(b);
    ASSERT_EQ(fa.filename(), fb.filename());
    for (const char* field : {"position", "velocity", "angularVelocity"})
        EXPECT_TRUE(readDataset(fa, field) == readDataset(fb, field)) << field;
    // the wear books and the surface: the same last line, and it did wear and move
    const auto la = demtest::readRows(a / "postProcessing/wear/0/wear.dat").back();
    const auto lb = demtest::readRows(b / "postProcessing/wear/0.04/wear.dat").back();
    EXPECT_EQ(la, lb);
    ASSERT_EQ(la.size(), 5u);
    EXPECT_GT(la[1], 0.0);  // abraded
    EXPECT_GT(la[4], 1e-6); // the surface moved by more than a micron somewhere
    EXPECT_TRUE(demtest::readText(a / "postProcessing/wear/0/drum_profile_0.08.dat") ==
                demtest::readText(b / "postProcessing/wear/0.04/drum_profile_0.08.dat"))
        << "the worn lifters' profiles differ";
}
