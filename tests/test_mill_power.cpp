// ctest-label: validation
// Energy balance of a rotating ball mill at steady state: the mean power its drive delivers,
// from the torque on the shell (wallForces' P = -T_wall . omega, integrated every step), equals
// the mean rate at which the charge dissipates energy (the energy books' damping, friction and
// rolling terms) within 2 %, as it must once the charge's mechanical energy no longer grows.
// The torque-based work also equals the books' own per-contact wall work (F . v_wall summed
// contact by contact), a second, independent sum, to round-off. The ballMill tutorial runs (cut
// short) and writes its power record and its STL.
#include "TestSupport.hpp"
#include "functions/WallForces.hpp"
#include "geometry/MillGeometry.hpp"
#include "walls/MeshWall.hpp"
#include "mesh/StlFile.hpp"
#include "mesh/TriangleMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace dem;

TEST(MillPower, DrivePowerEqualsDissipationAtSteadyState) {
    auto s = demtest::makeSim(7800.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 5e4, 0.3, 0.5);
    const double d = 0.012, R = 0.15;
    const double omega = 0.75 * std::sqrt(9.81 / (R - 0.5 * d)); // 75 % of critical
    demtest::addTurningMill(*s, 0.05, {8, 0.015, 0.015, 15.0}, omega);
    std::mt19937_64 rng(11);
    FillRequest req;
    req.region = Region::box(Vec3(-0.085, -0.018, -0.09), Vec3(0.085, 0.018, 0.04));
    req.sizes = SizeDistribution::fixed(d);
    req.density = 7800.0;
    req.count = 250;
    req.lattice = true;
    fillRegion(s->particles, req, rng, "test");
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.25 * d;
    s->trackEnergy = true;
    s->initialise();

    const double period = 2.0 * kPi / omega;
    auto mechanical = [&] { return s->energy().total(); };
    // one and a half turns to reach steady state, then two turns measured
    while (s->time() < 1.5 * period)
        s->step();
    const double t0 = s->time(), e0 = mechanical();
    const double diss0 = s->tally().dissipated(), books0 = s->tally().wallWork;
    double work = 0.0;
    while (s->time() < 3.5 * period) {
        s->step();
        work += s->dt * WallForcesFunction::wallPower(*s, 0);
    }
    const double span = s->time() - t0;
    const double power = work / span;
    const double dissipation = (s->tally().dissipated() - diss0) / span;
    const double drift = (mechanical() - e0) / span;
    std::printf("mill: drive power %.4f W, dissipation %.4f W, mechanical energy drift %.4f W\n",
                power, dissipation, drift);
    EXPECT_GT(power, 0.5) << "the drive lifts the charge";
    EXPECT_NEAR(power, dissipation, 0.02 * dissipation);
    EXPECT_NEAR(work, s->tally().wallWork - books0, 1e-6 * std::abs(work));
}

TEST(MillPower, BallMillTutorialWritesPowerAndItsStl) {
    // the tutorial's own case, cut to half a second: the mill is generated and written as STL,
    // and the wallForces function object records a positive drive power
    const auto dir = demtest::runTutorialCopy("dry/ballMill", "endTime: 4.0", "endTime: 0.5");
    const auto stl = readStl(dir / "constant" / "mill.stl");
    EXPECT_TRUE(TriangleMesh(stl).check().warnings("mill").empty());
    std::ifstream in(dir / "postProcessing" / "power" / "0" / "mill.dat");
    std::string header;
    std::getline(in, header);
    EXPECT_NE(header.find("meanPower"), std::string::npos) << header;
    double t, cols[11], work = 0.0, tLast = 0.0;
    std::size_t lines = 0;
    while (in >> t) {
        for (double& c : cols)
            in >> c;
        work = cols[10], tLast = t, ++lines;
    }
    EXPECT_GE(lines, 45u);
    EXPECT_NEAR(tLast, 0.5, 1e-6);
    EXPECT_GT(work / tLast, 1.0) << "the drive put energy into the charge";
}
