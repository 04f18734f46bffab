// ctest-label: unit
// A disk that fills mid-run. The run is given a file-size limit (ulimit -f, with SIGXFSZ
// ignored, so a write past it fails with EFBIG as a full disk fails with ENOSPC): the write
// that crosses it must end the run with a message that names the file, the system's reason and
// what is intact; the earlier snapshots (and the XDMF that lists them) and the last complete
// restart must be left whole, no temporary file behind; and once the space is back, -restart
// must finish the run as if it had never stopped (bit for bit against an unbroken run). A
// function's record that does not fit stops the run too, naming the function.
#include "TestSupport.hpp"

#include "output/SnapshotWriter.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// a small rotating drum: snapshots of 73 kB, restarts of 76 kB (measured), so a limit between
// the two lets the snapshots through and stops at the first restart
std::string caseText(double endTime, const std::string& functions = "") {
    std::ostringstream s;
    s << "time: {endTime: " << endTime << R"(, timeStep: 2.0e-5}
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
walls:
  - {name: drum, type: cylinder, material: steel, base: [0, 0, 0], axis: [0, 0, 1],
     radius: 0.03, length: 0.02, motion: {type: rotation, rpm: 60}}
interactions:
  - {between: [grain, grain], model: linearSpringDashpot, stiffness: 2000, restitution: 0.5,
     friction: 0.5}
  - {between: [grain, steel], model: linearSpringDashpot, stiffness: 2000, restitution: 0.5,
     friction: 0.4}
gravity: [0, -9.81, 0]
output:
  particles: {interval: 0.01}
  restart: {interval: 0.02}
  log: {interval: 0.02}
)" << functions;
    return s.str();
}

/// demRun on dir; with kib > 0 under a file-size limit of that many KiB. Returns the exit code.
int run(const fs::path& dir, double endTime, bool restart, long kib = 0,
        const std::string& functions = "") {
    std::ofstream(dir / "dem.yaml") << caseText(endTime, functions);
    std::string cmd = std::string(DEM_RUN_EXE) + " " + dir.string() + (restart ? " -restart" : "") +
                      " -threads 1";
    if (kib > 0)
        cmd = "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; exec " + cmd + "\"";
    const int st = std::system((cmd + " > " + (dir / "log.run").string() + " 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

std::vector<char> dataset(const fs::path& file, const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return {};
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    const hid_t t = H5Dget_type(d);
    std::vector<char> buf(H5Dget_storage_size(d));
    if (!buf.empty()) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    H5Tclose(t);
    H5Dclose(d);
    H5Fclose(f);
    return buf;
}

/// Files whose names start with '.' (the writers' temporaries) under dir's output folders.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const char* sub : {"particles", "restart"})
        if (fs::is_directory(dir / sub))
            for (const auto& e : fs::directory_iterator(dir / sub))
                if (e.path().filename().string()[0] == '.') out.push_back(e.path().string());
    return out;
}

/// Every snapshot the XDMF names is there and complete; returns their count.
int checkIndex(const fs::path& dir) {
    const std::string xdmf = demtest::readText(dir / "particles" / "particles.xdmf");
    const std::regex file("particles_[0-9]+\\.h5");
    std::set<std::string> named;
    for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), file);
         it != std::sregex_iterator(); ++it)
        named.insert(it->str());
    for (const std::string& n : named) {
        dem::SnapshotInfo info;
        EXPECT_TRUE(dem::readSnapshotInfo(dir / "particles" / n, info)) << n;
    }
    return static_cast<int>(named.size());
}

} // namespace

TEST(FullDisk, AFailedRestartWriteStopsCleanlyAndTheRunContinuesBitForBit) {
    const fs::path a = demtest::freshDir("fulldisk_whole"), b = demtest::freshDir("fulldisk_cut");
    ASSERT_EQ(run(a, 0.08, false), 0) << demtest::readText(a / "log.run");
    ASSERT_EQ(run(b, 0.04, false), 0) << demtest::readText(b / "log.run");
    const std::string before = demtest::readText(b / "restart" / "latest");
    const auto restartBytes = demtest::readText(b / "restart" / "restart_0000002000.bin");
    ASSERT_GT(restartBytes.size(), 74u * 1024) << "the restart must be over the limit";
    ASSERT_LT(fs::file_size(b / "particles" / "particles_0000002000.h5"), 74u * 1024)
        << "a snapshot must be under it";

    // the limit: snapshots pass, the restart at 0.06 s cannot be written
    EXPECT_EQ(run(b, 0.08, true, 74), 1);
    const std::string log = demtest::readText(b / "log.run");
    EXPECT_NE(log.find("cannot write the restart " + (b / "restart").string() +
                       "/restart_0000003000.bin: File too large"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("Intact: the restart restart/restart_0000002000.bin, the snapshots up to "
                       "t = 0.06 s"),
              std::string::npos)
        << log;
    EXPECT_EQ(demtest::readText(b / "restart" / "latest"), before);
    EXPECT_EQ(demtest::readText(b / "restart" / "restart_0000002000.bin"), restartBytes);
    EXPECT_TRUE(temporaries(b).empty()) << temporaries(b).front();
    EXPECT_EQ(checkIndex(b), 7) << "snapshots 0 to 0.06 s";

    // space again: the run continues from 0.04 s and ends where the unbroken one did
    ASSERT_EQ(run(b, 0.08, true), 0) << demtest::readText(b / "log.run");
    const fs::path fa = a / "particles" / "particles_0000004000.h5",
                   fb = b / "particles" / "particles_0000004000.h5";
    for (const char* field : {"position", "velocity", "angularVelocity", "id"}) {
        const auto da = dataset(fa, field), db = dataset(fb, field);
        ASSERT_FALSE(da.empty()) << field;
        EXPECT_TRUE(da == db) << field << " differs from the unbroken run";
    }
}

TEST(FullDisk, AFailedSnapshotWriteLeavesTheEarlierOnesListedAndWhole) {
    const fs::path d = demtest::freshDir("fulldisk_snapshot");
    ASSERT_EQ(run(d, 0.04, false), 0) << demtest::readText(d / "log.run");
    const std::string index = demtest::readText(d / "particles" / "particles.xdmf");
    // below a snapshot's size: the first one after the restart (0.05 s) fails
    EXPECT_EQ(run(d, 0.08, true, 40), 1);
    const std::string log = demtest::readText(d / "log.run");
    EXPECT_NE(log.find("cannot write " + (d / "particles").string() +
                       "/particles_0000002500.h5: File too large"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("Intact: the restart restart/restart_0000002000.bin, the snapshots up to "
                       "t = 0.04 s"),
              std::string::npos)
        << log;
    EXPECT_TRUE(temporaries(d).empty()) << temporaries(d).front();
    EXPECT_FALSE(fs::exists(d / "particles" / "particles_0000002500.h5"));
    EXPECT_EQ(demtest::readText(d / "particles" / "particles.xdmf"), index);
    EXPECT_EQ(checkIndex(d), 5);
}

TEST(FullDisk, AFailedRecordWriteStopsTheRunNamingTheFunction) {
    // an energy record every step (about 115 B a row): its file crosses the limit at 0.013 s,
    // before the first restart. Before, the stream's failure went unseen: the run
    // ended "successfully" with a record file cut at the limit.
    const fs::path d = demtest::freshDir("fulldisk_records");
    EXPECT_EQ(run(d, 0.04, false, 74, "functions:\n  books: {type: energy}\n"), 1);
    const std::string log = demtest::readText(d / "log.run");
    EXPECT_NE(log.find("function 'books': cannot write its records in " +
                       (d / "postProcessing" / "books" / "0").string() +
                       ": File too large (a full disk or a file-size limit)"),
              std::string::npos)
        << log;
    EXPECT_NE(log.find("Intact: no restart yet, the snapshots up to t = 0.01 s (particles/"
                       "particles.xdmf lists them). Free space (or raise the file-size limit) and "
                       "run it again (there is no restart to continue from)."),
              std::string::npos)
        << log;
    EXPECT_EQ(fs::file_size(d / "postProcessing" / "books" / "0" / "energy.dat"), 74u * 1024);
}
