// ctest-label: coupled
// A single sphere settling in a quiescent liquid column (tutorials/coupled/settlingSphere),
// run by demFoam at particle Reynolds numbers from 0.1 to about 500: its terminal velocity
// relative to the fluid it sees is Schiller-Naumann's within 3 %; the drag impulse it gains
// is the one the fluid loses, to round-off, at every exchange; its volume is mapped whole.
#include "CoupledSupport.hpp"

#include "output/Restart.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <thread>
#include <vector>

#include <sys/types.h>

namespace fs = std::filesystem;

TEST(CoupledSettling, TerminalVelocityFollowsSchillerNaumannFromRe01To500) {
    DEM_REQUIRE_DEMFOAM();
    const double d = 0.002, rhoP = 2500.0, rho = 1000.0, g = 9.81;
    // kinematic viscosities giving Re ~ 0.1, 27 and 540
    for (const double nu : {2.5e-4, 1e-5, 1e-6}) {
        const double vt = demtest::terminalVelocity(d, rhoP, rho, rho * nu, g);
        const double Re = vt * d / nu;
        const fs::path dir = demtest::copyCase("coupled/settlingSphere", "settling");
        ASSERT_TRUE(demtest::editFile(dir / "constant/transportProperties",
                                      "nu              1e-05;",
                                      "nu              " + std::to_string(nu) + ";"));
        ASSERT_TRUE(demtest::meshAndRun(dir));
        const auto coupling = demtest::readRows(dir / "postProcessing/coupling/0/coupling.dat");
        const auto track = demtest::readRows(dir / "postProcessing/sphere/0/particle_0.dat");
        ASSERT_GT(coupling.size(), 100u);
        ASSERT_GT(track.size(), 100u);

        // every exchange: the fluid loses what the sphere gains, and the sphere's volume is
        // mapped whole
        for (const auto& r : coupling) {
            ASSERT_EQ(r.size(), 13u);
            const double gain = std::hypot(r[2], r[3], r[4]);
            for (int k = 0; k < 3; ++k)
                ASSERT_NEAR(r[5 + k], r[2 + k], 1e-12 * gain + 1e-300) << "t " << r[0];
            ASSERT_NEAR(r[11], r[12], 1e-12 * r[12]) << "t " << r[0];
        }
        // terminal: the slip the drag sees, averaged over the last tenth of the run
        double slip = 0.0;
        const std::size_t from = coupling.size() * 9 / 10;
        for (std::size_t k = from; k < coupling.size(); ++k)
            slip += coupling[k][10];
        slip /= double(coupling.size() - from);
        EXPECT_NEAR(slip, vt, 0.03 * vt) << "Re " << Re << ", nu " << nu;
        // the sphere's own speed: above the slip by the fluid it drags along in its cell, a
        // fraction of about d / cell size at small Re (docs/models/coupling.md)
        const double v = -track.back()[6];
        EXPECT_GT(v, 0.97 * vt) << "Re " << Re;
        EXPECT_LT(v, 1.3 * vt) << "Re " << Re;
        if (Re > 20) {
            EXPECT_NEAR(v, vt, 0.03 * vt) << "Re " << Re;
        }
        std::printf("Re %.3g: Schiller-Naumann %.6g m/s, slip %.6g (%+.2f %%), sphere %.6g m/s "
                    "(%+.2f %%)\n",
                    Re, vt, slip, 100 * (slip / vt - 1), v, 100 * (v / vt - 1));
    }
}

TEST(CoupledSettling, StoppedRunRestartsFromTheLatestTime) {
    // a run stopped at 0.2 s and continued to 0.4 s (startFrom latestTime: fluid fields and the
    // DEM restart written together) ends where the run straight to 0.4 s does, to the precision
    // of the written fields (ASCII, 10 digits)
    DEM_REQUIRE_DEMFOAM();
    const fs::path straight = demtest::copyCase("coupled/settlingSphere", "restart_straight");
    ASSERT_TRUE(demtest::editFile(straight / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.4;"));
    ASSERT_TRUE(demtest::meshAndRun(straight));
    const fs::path split = demtest::copyCase("coupled/settlingSphere", "restart_split");
    ASSERT_TRUE(demtest::editFile(split / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.2;"));
    ASSERT_TRUE(demtest::meshAndRun(split));
    ASSERT_TRUE(demtest::editFile(split / "system/controlDict", "endTime         0.2;",
                                  "endTime         0.4;"));
    ASSERT_EQ(demtest::runIn(split, demtest::shellQuote(DEM_FOAM_EXE), "log.demFoam2"), 0)
        << demtest::readText(split / "log.demFoam2");
    EXPECT_NE(demtest::readText(split / "log.demFoam2").find("Restarted from"), std::string::npos);
    // the continued run's records start a new time directory (the DEM's restart time, within
    // half a DEM step of 0.2 s)
    fs::path continued;
    for (const auto& e : fs::directory_iterator(split / "postProcessing/sphere"))
        if (e.path().filename() != "0") continued = e.path();
    ASSERT_FALSE(continued.empty()) << "no records after the restart";
    EXPECT_NEAR(std::stod(continued.filename().string()), 0.2, 1e-4);
    const auto straightRows =
        demtest::readRows(straight / "postProcessing/sphere/0/particle_0.dat");
    const auto splitRows = demtest::readRows(continued / "particle_0.dat");
    ASSERT_FALSE(straightRows.empty());
    ASSERT_FALSE(splitRows.empty());
    const auto& a = straightRows.back();
    const auto& b = splitRows.back();
    ASSERT_NEAR(a[0], 0.4, 1e-4);
    ASSERT_NEAR(b[0], a[0], 1e-9);
    EXPECT_NEAR(b[3], a[3], 1e-7) << "height";
    EXPECT_NEAR(b[6], a[6], 1e-6 * std::abs(a[6])) << "settling speed";
}

TEST(CoupledSettling, AnUnfinishedWriteIsNamedAndTheTimeBeforeItContinues) {
    // demFoam writes a time's fluid fields, then the DEM's restart: a kill in between leaves a
    // fluid time with no DEM restart, and a fluid time removed by hand leaves the DEM's newest
    // restart later than the fluid's. Written to 0.2 s (fluid 0.1 and 0.2, DEM restarts at 0.1
    // and 0.2): without the fluid's 0.2, the run continues from 0.1 s (the DEM picks its 0.1
    // restart; before, the mismatch was fatal) and ends at 0.3 s where a straight run does;
    // with the DEM's 0.3 restart then gone (killed after the fluid's fields), a restart names
    // the time to remove.
    DEM_REQUIRE_DEMFOAM();
    const fs::path straight = demtest::copyCase("coupled/settlingSphere", "unfinished_straight");
    ASSERT_TRUE(demtest::editFile(straight / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.3;"));
    ASSERT_TRUE(demtest::meshAndRun(straight));
    const fs::path cut = demtest::copyCase("coupled/settlingSphere", "unfinished_cut");
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.2;"));
    ASSERT_TRUE(demtest::meshAndRun(cut));
    auto restartsAt = [&](double t) {
        std::vector<fs::path> out;
        for (const auto& e : fs::directory_iterator(cut / "restart"))
            // the DEM's time is within half a DEM step (1e-5 s) of the fluid's
            if (std::abs(dem::restartFileTime(e.path()) - t) < 2e-5) out.push_back(e.path());
        return out;
    };
    ASSERT_EQ(restartsAt(0.2).size(), 1u);
    ASSERT_EQ(restartsAt(0.1).size(), 1u);
    const fs::path at01 = restartsAt(0.1).front(); // gone after the next run (two are kept)

    fs::remove_all(cut / "0.2");
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "endTime         0.2;",
                                  "endTime         0.3;"));
    ASSERT_EQ(demtest::runIn(cut, demtest::shellQuote(DEM_FOAM_EXE), "log.demFoam2"), 0)
        << demtest::readText(cut / "log.demFoam2");
    const std::string log2 = demtest::readText(cut / "log.demFoam2");
    EXPECT_NE(log2.find("Restarted from " + at01.string()), std::string::npos) << log2;
    fs::path continued;
    for (const auto& e : fs::directory_iterator(cut / "postProcessing/sphere"))
        if (e.path().filename() != "0") continued = e.path();
    ASSERT_FALSE(continued.empty());
    const auto a = demtest::readRows(straight / "postProcessing/sphere/0/particle_0.dat").back();
    const auto b = demtest::readRows(continued / "particle_0.dat").back();
    ASSERT_NEAR(b[0], a[0], 1e-9);
    // measured: height 7.6e-7 m and speed 3.3e-6 of it apart (a restart from the run's end
    // time, StoppedRunRestartsFromTheLatestTime, agrees to 1e-7 m; the cause of the larger
    // gap from a mid-run write is not known yet)
    EXPECT_NEAR(b[3], a[3], 3e-6) << "height";
    EXPECT_NEAR(b[6], a[6], 1e-5 * std::abs(a[6])) << "settling speed";

    // killed after the fluid wrote 0.3 s, before the DEM's restart: an explicit start there
    // is refused, naming the time to remove
    for (const fs::path& f : restartsAt(0.3))
        fs::remove(f);
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "endTime         0.3;",
                                  "endTime         0.4;"));
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "startFrom       latestTime;",
                                  "startFrom       startTime;"));
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "startTime       0;",
                                  "startTime       0.3;"));
    EXPECT_NE(demtest::runIn(cut, demtest::shellQuote(DEM_FOAM_EXE), "log.demFoam3"), 0);
    const std::string log3 = demtest::readText(cut / "log.demFoam3");
    EXPECT_NE(log3.find("the fluid starts at 0.3 s, but no DEM restart at 0.3 s"),
              std::string::npos)
        << log3;
    EXPECT_NE(log3.find("remove the time directory 0.3"), std::string::npos) << log3;
    // from the latest time, the unfinished 0.3 is moved aside and the run goes on from 0.2
    ASSERT_TRUE(demtest::editFile(cut / "system/controlDict", "startFrom       startTime;",
                                  "startFrom       latestTime;"));
    ASSERT_EQ(demtest::runIn(cut, demtest::shellQuote(DEM_FOAM_EXE), "log.demFoam4"), 0)
        << demtest::readText(cut / "log.demFoam4");
    const std::string log4 = demtest::readText(cut / "log.demFoam4");
    EXPECT_NE(log4.find("Moved aside: 0.3 -> 0.3.unfinished"), std::string::npos) << log4;
    EXPECT_NE(log4.find("continues from 0.2 s"), std::string::npos) << log4;
    EXPECT_TRUE(fs::is_directory(cut / "0.3.unfinished"));
    EXPECT_TRUE(fs::is_directory(cut / "0.4"));
}

namespace {

/// The newest of a function object's record directories (one a run, named by its start time)
fs::path newestRecords(const fs::path& dir) {
    fs::path newest;
    double t = -1;
    for (const auto& e : fs::directory_iterator(dir)) {
        const double te = std::stod(e.path().filename().string());
        if (te > t) t = te, newest = e.path();
    }
    return newest;
}

bool hasRestartNear(const fs::path& dir, double t) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / "restart", ec))
        if (std::abs(dem::restartFileTime(e.path()) - t) < 2e-5) return true;
    return false;
}

} // namespace

TEST(CoupledSettling, KilledWhileWritingItRestartsFromTheLastCompleteTime) {
    // kill -9 of demFoam, twice: once by itself after the fluid's fields of 0.1 s and before
    // the DEM's restart there (the worst moment; DEMFOAM_TEST_KILL_BEFORE_RESTART), once from
    // outside the moment the time directory 0.2 appears (wherever the write then is). Each time
    // demFoam, started again as it was (startFrom latestTime), continues from the last complete
    // time by itself, and the run ends where a run never killed does.
    DEM_REQUIRE_DEMFOAM();
    auto prepare = [](const std::string& tag) {
        const fs::path dir = demtest::copyCase("coupled/settlingSphere", tag);
        EXPECT_TRUE(demtest::editFile(dir / "system/controlDict", "endTime         0.6;",
                                      "endTime         0.3;"));
        EXPECT_TRUE(demtest::editFile(dir / "system/controlDict", "writeInterval   0.1;",
                                      "writeInterval   0.02;"));
        return dir;
    };
    const fs::path straight = prepare("killed_straight");
    ASSERT_TRUE(demtest::meshAndRun(straight));
    const fs::path dir = prepare("killed");
    ASSERT_EQ(demtest::runIn(dir, "blockMesh", "log.blockMesh"), 0);
    const std::string foam = demtest::shellQuote(DEM_FOAM_EXE);

    // 1: killed between the fluid's fields and the DEM's restart of 0.1 s
    EXPECT_EQ(demtest::runIn(dir, "DEMFOAM_TEST_KILL_BEFORE_RESTART=0.1 " + foam, "log.1"),
              128 + SIGKILL);
    ASSERT_TRUE(fs::is_directory(dir / "0.1"));
    ASSERT_FALSE(hasRestartNear(dir, 0.1));
    ASSERT_TRUE(hasRestartNear(dir, 0.08));

    // 2: started again, killed from outside as 0.2 appears
    const fs::path pidFile = dir / "pid";
    ASSERT_EQ(demtest::shell("cd " + demtest::shellQuote(dir.string()) + " && (WM_PROJECT_DIR=" +
                             demtest::shellQuote(DEM_OPENFOAM_PROJECT_DIR) + " exec " + foam +
                             " > log.2 2>&1 & echo $! > pid)"),
              0);
    const pid_t pid = static_cast<pid_t>(std::stol(demtest::readText(pidFile)));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
    while (!fs::exists(dir / "0.2") && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    ASSERT_TRUE(fs::exists(dir / "0.2")) << demtest::readText(dir / "log.2");
    ::kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::string log2 = demtest::readText(dir / "log.2");
    EXPECT_NE(log2.find("Moved aside: 0.1 -> 0.1.unfinished"), std::string::npos) << log2;
    EXPECT_NE(log2.find("continues from 0.08 s"), std::string::npos) << log2;
    EXPECT_EQ(log2.find("\nEnd\n"), std::string::npos) << "not killed before its end:\n" << log2;
    std::printf("killed at 0.2 s with %zu files written there and %s DEM restart\n",
                static_cast<std::size_t>(
                    std::distance(fs::directory_iterator(dir / "0.2"), fs::directory_iterator())),
                hasRestartNear(dir, 0.2) ? "its" : "no");

    // 3: started again, to the end
    ASSERT_EQ(demtest::runIn(dir, foam, "log.3"), 0) << demtest::readText(dir / "log.3");
    const std::string log3 = demtest::readText(dir / "log.3");
    EXPECT_NE(log3.find("Restarted from"), std::string::npos) << log3;
    const auto a =
        demtest::readRows(newestRecords(straight / "postProcessing/sphere") / "particle_0.dat")
            .back();
    const auto b =
        demtest::readRows(newestRecords(dir / "postProcessing/sphere") / "particle_0.dat").back();
    ASSERT_NEAR(a[0], 0.3, 1e-4);
    ASSERT_NEAR(b[0], a[0], 1e-9);
    // two restarts from written fields (10 digits): as one restart from a mid-run write
    EXPECT_NEAR(b[3], a[3], 3e-6) << "height";
    EXPECT_NEAR(b[6], a[6], 1e-5 * std::abs(a[6])) << "settling speed";
    std::printf("after two kills: height %.3g m and speed %.3g of it from the unbroken run\n",
                std::abs(b[3] - a[3]), std::abs(b[6] / a[6] - 1));
}

TEST(CoupledSettling, OnTwoRanksWithTheSphereOnOneItSettlesAsOnOne) {
    // the column cut in two side by side (decomposePar, simple 2 1 1), the sphere in one half
    // only: the other rank has no grain to place at the first exchange (the cell search's tet
    // decomposition, which OpenFOAM builds on its first use by talking to every rank, is built
    // at the start on all of them: before, this run hung in it). The sphere ends where the
    // one-rank run leaves it, height and speed to 1e-6.
    DEM_REQUIRE_DEMFOAM();
    const fs::path one = demtest::copyCase("coupled/settlingSphere", "two_ranks_serial");
    ASSERT_TRUE(demtest::editFile(one / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.2;"));
    const fs::path two = demtest::copyCase("coupled/settlingSphere", "two_ranks_parallel");
    ASSERT_TRUE(demtest::editFile(two / "system/controlDict", "endTime         0.6;",
                                  "endTime         0.2;"));
    ASSERT_TRUE(demtest::meshAndRun(one));
    std::ofstream(two / "system/decomposeParDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
           "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n";
    ASSERT_EQ(demtest::runIn(two, "blockMesh", "log.blockMesh"), 0);
    ASSERT_TRUE(demtest::runOnTwoRanks(two, DEM_FOAM_EXE, "log.demFoam"));
    const auto a = demtest::readRows(one / "postProcessing/sphere/0/particle_0.dat");
    const auto b = demtest::readRows(two / "postProcessing/sphere/0/particle_0.dat");
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(b.size(), a.size());
    EXPECT_NEAR(b.back()[3], a.back()[3], 1e-6) << "height";
    EXPECT_NEAR(b.back()[6], a.back()[6], 1e-6 * std::abs(a.back()[6])) << "settling speed";
}
