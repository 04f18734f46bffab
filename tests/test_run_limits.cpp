// What a run says of its own limits: a run that blows up stops at the step it happens (the
// neighbour list's per-step pass over the positions sees a position that is not finite), with a
// message naming the particle and the likely cause (before, the energy check found it only
// every 1000 steps or at a log time); the start-up banner says how much its snapshots will take.
#include "TestSupport.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace dem;

namespace {

/// Three resting spheres of 2 mm, apart, in a gravity-free box of nothing.
std::unique_ptr<Simulation> threeSpheres() {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.5);
    for (int k = 0; k < 3; ++k)
        s->particles.addSphere(10 + k, 0, 0.001, 2500.0, Vec3(0.005 * k, 0, 0));
    s->dt = s->minCollisionTime(1.0) / 20;
    s->skin = 0.0005;
    s->initialise();
    return s;
}

} // namespace

TEST(BlowUp, ANonFiniteVelocityStopsTheRunAtThatStepNamingTheParticle) {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        auto s = threeSpheres();
        for (int k = 0; k < 10; ++k)
            s->step();
        s->particles.v[1] = Vec3(bad, 0, 0); // the kick a broken force would give
        try {
            s->step();
            FAIL() << "the step with a non-finite particle ran on";
        } catch (const RunError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("blew up at step 11"), std::string::npos) << m;
            EXPECT_NE(m.find("1 particle no longer finite"), std::string::npos) << m;
            EXPECT_NE(m.find("particle 11 (radius 0.001 m)"), std::string::npos) << m;
            // no contact was deep: the cause named is outside the grain contacts
            EXPECT_NE(m.find("outside the grain contacts"), std::string::npos) << m;
            EXPECT_NE(m.find("1/20 of the shortest binary collision time"), std::string::npos) << m;
        }
    }
}

TEST(BlowUp, FiniteRunsAreNotStopped) {
    auto s = threeSpheres();
    s->particles.v[0] = Vec3(0.5, 0, 0); // it hits the next one: contacts, nothing wrong
    for (int k = 0; k < 2000; ++k)
        ASSERT_NO_THROW(s->step()) << "step " << k;
    EXPECT_TRUE(s->particles.x[2].allFinite());
}

TEST(OutputVolume, TheBannerSaysWhatTheSnapshotsWillTake) {
    // tutorials/dry/settlingBox cut to 0.06 s, a snapshot every 0.02 s: 3 more after the first,
    // each the first one's size
    const auto dir = demtest::runTutorialCopy("dry/settlingBox", "endTime: 0.4", "endTime: 0.06");
    const std::string log = demtest::readText(dir / "log");
    const auto at = log.find("Snapshots   ");
    ASSERT_NE(at, std::string::npos) << log;
    std::istringstream line(log.substr(at + 12));
    long more = 0;
    std::string word1, word2; // "more of"
    double each = 0;
    line >> more >> word1 >> word2 >> each;
    EXPECT_EQ(more, 3) << log.substr(at, 120);
    const double first =
        static_cast<double>(std::filesystem::file_size(dir / "particles/particles_0000000000.h5"));
    EXPECT_NEAR(each, first / 1e6, 1e-3 * first / 1e6) << log.substr(at, 120);
    EXPECT_NE(log.find("free on the case's disk"), std::string::npos);
    // and the two restarts kept: estimated at 320 B a particle before the first is written,
    // within 30 % of the one the run wrote
    const auto r = log.find("two restarts of about ", at);
    ASSERT_NE(r, std::string::npos) << log.substr(at, 160);
    std::istringstream rest(log.substr(r + 22));
    double restartMb = 0, totalMb = 0;
    std::string mb, about;
    rest >> restartMb >> mb >> about >> totalMb;
    double written = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "restart"))
        if (e.path().extension() == ".bin")
            written = static_cast<double>(std::filesystem::file_size(e.path())) / 1e6;
    ASSERT_GT(written, 0);
    EXPECT_NEAR(restartMb, written, 0.3 * written) << log.substr(at, 160);
    EXPECT_NEAR(totalMb, 3 * each + 2 * restartMb, 1e-3 * totalMb) << log.substr(at, 160);
}

TEST(OutputVolume, TheBannerCountsTheWallRecords) {
    // the ball-mill tutorial cut to 0.1 s, its liner's stresses every 0.025 s: the banner's
    // "wall records" (each record's points, triangles and fields, times the records to come)
    // within 10 % of what the run wrote (HDF5's own headers are the difference)
    const auto dir = demtest::runTutorialCopy("dry/ballMill", "endTime: 4.0", "endTime: 0.1");
    std::string yaml = demtest::readText(dir / "dem.yaml");
    const std::string from = "liner: {type: wallStresses, interval: 1.0}";
    ASSERT_NE(yaml.find(from), std::string::npos);
    yaml.replace(yaml.find(from), from.size(), "liner: {type: wallStresses, interval: 0.025}");
    std::ofstream(dir / "dem.yaml") << yaml;
    std::filesystem::remove_all(dir / "postProcessing");
    ASSERT_TRUE(demtest::runDemRun(dir, 0, "log2"));
    const std::string log = demtest::readText(dir / "log2");
    const auto at = log.find(", wall records ");
    ASSERT_NE(at, std::string::npos) << log.substr(0, 2000);
    const double said = std::stod(log.substr(at + 15)) * 1e6;
    double written = 0;
    for (const auto& e :
         std::filesystem::recursive_directory_iterator(dir / "postProcessing/liner"))
        if (e.path().extension() == ".h5") written += static_cast<double>(e.file_size());
    ASSERT_GT(written, 0);
    EXPECT_NEAR(said, written, 0.1 * written) << log.substr(at, 120);
    std::printf("wall records: said %.4g MB, written %.4g MB\n", said / 1e6, written / 1e6);
}
