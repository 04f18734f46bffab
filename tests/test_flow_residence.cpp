// ctest-label: unit
// Flow rates and residence times (functions/FlowRate, functions/ResidenceTime):
//   - plug flow: particles fed at one place and carried at a fixed speed u (no gravity, no
//     contacts) all take exactly L/u to a plane L downstream, so the RTD's mean is L/u and its
//     variance nil; a region's contents spread uniformly over [x0, x1] reach an outlet at X in
//     (X - x)/u, uniform, so its mean is (X - (x0 + x1)/2)/u and its variance (x1 - x0)^2/(12 u^2);
//   - the mass that crossed a plane equals what an outlet just behind it removed, plus what is
//     between the two, particle by particle;
//   - the closed-vessel dispersion relation inverts to the Peclet number it came from.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "creation/Inlet.hpp"
#include "creation/Outlet.hpp"
#include "functions/FunctionObjectTable.hpp"
#include "functions/ResidenceStatistics.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace dem;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<FunctionObject> function(const std::string& name, const std::string& yaml) {
    return makeFunctionObject(name, Dict(YAML::Load(yaml), "test.yaml", "functions." + name));
}

std::vector<double> firstLine(const fs::path& file) {
    const auto rows = demtest::readRows(file);
    return rows.empty() ? std::vector<double>{} : rows.front();
}
std::vector<double> lastLine(const fs::path& file) {
    const auto rows = demtest::readRows(file);
    return rows.empty() ? std::vector<double>{} : rows.back();
}

/// Beads of 2 mm carried along +x at u, no gravity: fed by an inlet whose centres all lie
/// within 1e-5 m of x = 0 (or none), taken out by an outlet beyond x = X.
std::unique_ptr<Simulation> carried(double u, double X, bool feed) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
    if (feed) {
        InletSpec in;
        in.region = Region::box(Vec3(-0.00101, 0, 0), Vec3(0.00101, 0.1, 0.1));
        in.sizes = SizeDistribution::fixed(0.002);
        in.density = 2500.0;
        in.numberRate = 400.0;
        in.velocity = Vec3(u, 0, 0);
        s->exchanges.push_back(std::make_unique<Inlet>("feed", in));
    }
    OutletSpec o;
    o.planePoint = Vec3(X, 0, 0);
    o.planeNormal = Vec3::UnitX();
    s->exchanges.push_back(std::make_unique<Outlet>("out", o));
    s->dt = 1e-4;
    s->skin = 0.001;
    return s;
}

} // namespace

TEST(ResidenceTime, PlugFlowTakesLengthOverSpeed) {
    const double u = 0.5, L = 0.2;
    auto s = carried(u, 0.25, true);
    s->expectParticle(0, 2500.0 * kPi / 6 * 8e-9, 0.001);
    s->initialise();
    auto f = function("rtd", "{type: residenceTime, interval: 0.1, from: {inlet: feed}, "
                             "to: {plane: {point: [0.2, 0, 0], normal: [1, 0, 0]}}, bins: 10}");
    const fs::path dir = demtest::freshDir("residence_plug");
    demtest::runWithFunction(*s, *f, dir, 1.0);
    // count mean variance sigma2Theta peclet dispersionNumber shortest longest
    const std::vector<double> sum = firstLine(dir / "postProcessing/rtd/0/summary.dat");
    ASSERT_EQ(sum.size(), 8u);
    // fed over 0.6 s (those fed later are still on their way) at 400 per second
    EXPECT_NEAR(sum[0], 0.6 * 400, 2);
    // each is seen across the plane at the first step's end after it crossed: up to one step
    // late, and up to 1e-5/u early or late for where it was fed
    EXPECT_NEAR(sum[1], L / u, s->dt + 2e-5 / u);
    EXPECT_GE(sum[6], L / u - 2e-5 / u - 1e-9);
    EXPECT_LE(sum[7], L / u + s->dt + 2e-5 / u + 1e-9);
    EXPECT_GT(sum[4], 1e4); // plug flow: the Peclet number is huge
    // the series' last line: entered, left, inside add up
    const std::vector<double> last = lastLine(dir / "postProcessing/rtd/0/residenceTime.dat");
    ASSERT_EQ(last.size(), 6u);
    EXPECT_EQ(last[1], last[2] + last[3]);
    EXPECT_NEAR(last[1], 400.0, 1.0);
}

TEST(ResidenceTime, RegionContentsToAnOutletSpreadAsTheirPlaces) {
    const double u = 0.4, X = 0.3;
    auto s = carried(u, X, false);
    // 200 beads evenly along x in [0.05, 0.15] (rows in y so that none touch)
    const int n = 200;
    for (int k = 0; k < n; ++k)
        s->particles.addSphere(k, 0, 0.001, 2500.0,
                               Vec3(0.05 + 0.1 * (k + 0.5) / n, 0.003 * (k % 20), 0.0),
                               Vec3(u, 0, 0));
    s->initialise();
    auto f = function("rtd", "{type: residenceTime, from: {region: {type: box, min: [0, -1, -1], "
                             "max: [0.2, 1, 1]}, time: 0.1}, to: {outlet: out}}");
    const fs::path dir = demtest::freshDir("residence_region");
    demtest::runWithFunction(*s, *f, dir, 1.0);
    // tagged at t = 0.1, when they span [0.09, 0.19]
    const double x0 = 0.05 + 0.1 * u, x1 = 0.15 + 0.1 * u;
    const std::vector<double> sum = firstLine(dir / "postProcessing/rtd/0/summary.dat");
    ASSERT_EQ(sum.size(), 8u);
    EXPECT_EQ(sum[0], n);
    // an outlet removes a particle at the first step's end beyond X: half a step late on
    // average; the even spacing's variance is (1 - 1/n^2) of the uniform's
    EXPECT_NEAR(sum[1], (X - 0.5 * (x0 + x1)) / u + 0.5 * s->dt, 0.5 * s->dt);
    const double var = (x1 - x0) * (x1 - x0) / (12 * u * u) * (1.0 - 1.0 / (n * n));
    EXPECT_NEAR(sum[2], var, 0.02 * var);
    // E(t) integrates to one over the histogram
    const auto rows = demtest::readRows(dir / "postProcessing/rtd/0/rtd.dat");
    ASSERT_EQ(rows.size(), 40u);
    const double width = 2.0 * rows[0][0];
    double integral = 0.0;
    for (const auto& r : rows)
        integral += r[1] * width;
    EXPECT_NEAR(integral, 1.0, 1e-9);
}

TEST(FlowRate, MassThroughAPlaneIsWhatTheOutletBehindItRemoved) {
    // beads fall from an inlet through a plane at z = 0.05 to an outlet below z = 0.04
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.0);
    InletSpec in;
    in.region = Region::box(Vec3(0, 0, 0.2), Vec3(0.1, 0.1, 0.25));
    const auto file = demtest::freshDir("flow_sizes") / "sizes.yaml";
    std::ofstream(file) << "d: {distribution: uniform, min: 0.002, max: 0.004}\n";
    in.sizes = SizeDistribution::read(Dict::load(file.string()).sub("d"));
    in.density = 2500.0;
    in.massRate = 0.05;
    s->exchanges.push_back(std::make_unique<Inlet>("feed", in));
    OutletSpec o;
    o.planePoint = Vec3(0, 0, 0.04);
    o.planeNormal = -Vec3::UnitZ();
    s->exchanges.push_back(std::make_unique<Outlet>("out", o));
    s->expectParticle(0, 2500.0 * kPi / 6 * 8e-9, 0.002);
    s->dt = 5e-5;
    s->skin = 0.001;
    s->initialise();
    auto f = function("flow", "{type: flowRate, interval: 0.05, plane: {point: [0, 0, 0.05], "
                              "normal: [0, 0, -1]}, sizeClasses: [0.003]}");
    const fs::path dir = demtest::freshDir("flow_plane");
    demtest::runWithFunction(*s, *f, dir, 0.6);
    const Outlet& out = static_cast<const Outlet&>(*s->exchanges[1]);
    ASSERT_GT(out.removedCount(), 50.0);
    double betweenMass = 0.0, between = 0.0;
    for (std::size_t k = 0; k < s->particles.size(); ++k)
        if (s->particles.x[k].z() < 0.05) between += 1, betweenMass += s->particles.mass[k];
    // time count mass massRate numberRate mass_grain mass_lt0.003 mass_ge0.003
    const std::vector<double> last = lastLine(dir / "postProcessing/flow/0/flowRate.dat");
    ASSERT_EQ(last.size(), 8u);
    EXPECT_EQ(last[1], out.removedCount() + between);
    const double written = 1e-9 * last[2]; // the file's 10 digits
    EXPECT_NEAR(last[2], out.removedMass() + betweenMass, written);
    EXPECT_NEAR(last[5], last[2], written); // one material
    EXPECT_NEAR(last[6] + last[7], last[2], written);
    EXPECT_GT(last[6], 0.0);
    EXPECT_GT(last[7], 0.0);
}

TEST(ResidenceStatistics, ClosedVesselRelationInverts) {
    // sigma^2 = 2/Pe - 2/Pe^2 (1 - e^-Pe): Pe = 10 gives 0.2 - 0.02 (1 - e^-10)
    EXPECT_NEAR(closedVesselVariance(10.0), 0.2 - 0.02 * (1.0 - std::exp(-10.0)), 1e-15);
    for (double pe : {1e-3, 0.1, 1.0, 10.0, 100.0, 1e4})
        EXPECT_NEAR(closedVesselPeclet(closedVesselVariance(pe)) / pe, 1.0, 1e-6) << pe;
    EXPECT_EQ(closedVesselPeclet(1.0), 0.0); // a mixed tank
    // an exponential RTD (a mixed tank) has sigma_theta^2 = 1: Pe -> 0
    std::vector<double> t;
    for (int k = 0; k < 100000; ++k)
        t.push_back(-std::log(1.0 - (k + 0.5) / 100000.0));
    const ResidenceStatistics st = residenceStatistics(t);
    EXPECT_NEAR(st.mean, 1.0, 1e-3);
    EXPECT_NEAR(st.sigma2Theta, 1.0, 5e-3);
    EXPECT_LT(st.peclet, 0.02);
}

TEST(ResidenceTime, BadInputNamesTheKey) {
    EXPECT_THROW(function("r", "{type: residenceTime, from: {}, to: {outlet: out}}"), CaseError);
    EXPECT_THROW(function("r", "{type: residenceTime, from: {inlet: a, region: {type: box, min: "
                               "[0,0,0], max: [1,1,1]}}, to: {outlet: out}}"),
                 CaseError);
    auto s = carried(0.1, 0.2, false);
    auto f = function("r", "{type: residenceTime, from: {inlet: nowhere}, to: {outlet: out}}");
    try {
        f->start(*s, demtest::freshDir("residence_bad"));
        FAIL() << "no error for an unknown inlet";
    } catch (const CaseError& e) {
        EXPECT_NE(std::string(e.what()).find("nowhere"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("out"), std::string::npos) << e.what();
    }
}

TEST(ResidenceTime, ToSeveralOutletsTimesEachAtItsOwn) {
    // the region test's 200 beads, the rows with y < 0.03 taken by a box outlet from x = 0.25,
    // the others by the plane outlet beyond x = 0.3: each row's time is its own distance / u
    const double u = 0.4, X = 0.3, Xa = 0.25;
    auto s = carried(u, X, false);
    OutletSpec a;
    a.region = std::make_shared<Region>(Region::box(Vec3(Xa, -1, -1), Vec3(0.35, 0.0295, 1)));
    s->exchanges.insert(s->exchanges.begin(), std::make_unique<Outlet>("early", a));
    const int n = 200;
    double want = 0.0;
    for (int k = 0; k < n; ++k) {
        const Vec3 x(0.05 + 0.1 * (k + 0.5) / n, 0.003 * (k % 20), 0.0);
        s->particles.addSphere(k, 0, 0.001, 2500.0, x, Vec3(u, 0, 0));
        // a box outlet takes a centre inside it, the plane one beyond it: both a step late at
        // most, half a step on average
        want += ((x.y() < 0.0295 ? Xa : X) - x.x()) / u;
    }
    want /= n;
    s->initialise();
    auto f = function("rtd", "{type: residenceTime, from: {region: {type: box, min: [0, -1, -1], "
                             "max: [0.2, 1, 1]}, time: 0}, to: {outlet: [early, out]}}");
    const fs::path dir = demtest::freshDir("residence_outlets");
    demtest::runWithFunction(*s, *f, dir, 1.0);
    const std::vector<double> sum = firstLine(dir / "postProcessing/rtd/0/summary.dat");
    ASSERT_EQ(sum.size(), 8u);
    EXPECT_EQ(sum[0], n);
    EXPECT_NEAR(sum[1], want + 0.5 * s->dt, 0.5 * s->dt);
}
