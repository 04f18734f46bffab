// Collision energy spectra (functions/CollisionSpectra): balls dropped from known heights onto a
// floor each book one collision that dissipates m g h (1 - e^2) with an impact energy m g h; the
// kinds of collision (grain-grain, grain with each wall) are kept apart, each with the energies
// of its own collisions; the bins and the rates above E follow from the counts.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/CollisionSpectra.hpp"
#include "io/Dict.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

using namespace dem;
namespace fs = std::filesystem;

namespace {

CollisionSpectraFunction spectraFunction(const std::string& yaml) {
    return CollisionSpectraFunction("spectra",
                                    Dict(YAML::Load(yaml), "test.yaml", "functions.spectra"));
}

/// Runs sim with f watching to time t, then ends the run as the driver does (the collisions
/// still open are closed and counted).
void runAndEnd(Simulation& sim, CollisionSpectraFunction& f, const fs::path& dir, double t) {
    f.start(sim, dir);
    sim.addObserver(f.contactObserver());
    f.maybeExecute(sim, true);
    while (sim.time() < t - 0.5 * sim.dt) {
        sim.step();
        f.maybeExecute(sim);
    }
    sim.closeCollisions();
    f.end(sim);
}

/// Balls of radius r dropped at rest from heights h (centre above the touch height) onto a
/// frictionless plane floor with restitution e, 5 cm apart along x.
std::unique_ptr<Simulation> droppedBalls(double e, double g, double r,
                                         const std::vector<double>& h) {
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -g);
    demtest::setLinearLaw(*s, 1e5, e, 0.0);
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    for (std::size_t k = 0; k < h.size(); ++k)
        s->particles.addSphere(static_cast<ParticleId>(k), 0, r, 2500.0,
                               Vec3(0.05 * static_cast<double>(k), 0.0, r + h[k]));
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.001;
    s->initialise();
    return s;
}

/// The bin of spectrum s that holds energy e.
std::size_t binOf(const EnergySpectrum& s, double e) {
    std::size_t b = 0;
    while (b + 1 < s.bins() && s.lowerEdge(b + 1) <= e)
        ++b;
    return b;
}

} // namespace

TEST(EnergySpectrum, BinsAreLogarithmicAndCountsAtLeastSumFromTheTop) {
    EnergySpectrum s(1e-6, 1e-2, 10);
    ASSERT_EQ(s.bins(), 40u);
    EXPECT_DOUBLE_EQ(s.lowerEdge(0), 1e-6);
    EXPECT_NEAR(s.lowerEdge(10), 1e-5, 1e-18);
    EXPECT_NEAR(s.lowerEdge(40), 1e-2, 1e-15);
    s.add(0.0);            // below the range (an enduring contact that took nothing)
    s.add(1e-6);           // the lowest edge belongs to bin 0
    s.add(1.5e-6);         // still bin 1's lower neighbour: 10^(1/10) = 1.2589 -> bin 1
    s.add(s.lowerEdge(7)); // an edge goes to the bin above it
    s.add(5e-2);           // above the top
    EXPECT_EQ(s.total(), 5u);
    EXPECT_EQ(s.below(), 1u);
    EXPECT_EQ(s.above(), 1u);
    EXPECT_EQ(s.count(0), 1u);
    EXPECT_EQ(s.count(1), 1u);
    EXPECT_EQ(s.count(7), 1u);
    EXPECT_EQ(s.count(6), 0u);
    EXPECT_EQ(s.countAtLeast(0), 4u); // all but the one below the range
    EXPECT_EQ(s.countAtLeast(2), 2u);
    EXPECT_EQ(s.countAtLeast(8), 1u);
    EXPECT_DOUBLE_EQ(s.energy(7), s.lowerEdge(7));
    EXPECT_THROW(EnergySpectrum(0.0, 1.0, 10), std::invalid_argument);
}

TEST(CollisionSpectra, DroppedBallsDissipateMghTimesOneMinusESquared) {
    // Three balls (r = 5 mm) dropped at rest from heights h = 4, 8, 16 cm (centre above the touch
    // height) onto a plane floor, far apart, frictionless. Each first bounce dissipates
    // m g h (1 - e^2) and meets the floor with 1/2 m v^2 = m g h; every later bounce, and the
    // resting contact each ends in, takes at most the e^2 m g h left, below the first bounce of
    // the lowest ball. So the three largest collisions are the three first bounces.
    const double e = 0.3, g = 9.81, r = 0.005;
    const std::vector<double> h = {0.04, 0.08, 0.16};
    auto s = droppedBalls(e, g, r, h);
    const double m = s->particles.mass[0];
    // bins of 1/20 decade placed so that the lowest first bounce sits mid-bin (the others are
    // 2 and 4 times it: 6.02 and 12.04 bins higher, also well inside theirs)
    const double e1 = m * g * h[0] * (1.0 - e * e);
    const double lo = e1 / std::pow(10.0, 0.5 / 20.0) / 1000.0;
    std::ostringstream yaml;
    yaml << std::setprecision(17) << "{type: collisionSpectra, interval: 0.05, energyRange: [" << lo
         << ", " << 100.0 * e1 << "], binsPerDecade: 20}";
    auto f = spectraFunction(yaml.str());
    const fs::path dir = demtest::freshDir("collisionSpectra_drop");
    runAndEnd(*s, f, dir, 0.5); // the last ball is at rest by 0.34 s

    ASSERT_EQ(f.kind("grain-grain"), nullptr) << "no two balls met";
    const auto* k = f.kind("grain-wall_floor");
    ASSERT_NE(k, nullptr);
    const EnergySpectrum& diss = k->spectrum[CollisionSpectraFunction::dissipated];
    const EnergySpectrum& normal = k->spectrum[CollisionSpectraFunction::normal];
    const EnergySpectrum& shear = k->spectrum[CollisionSpectraFunction::shear];
    const EnergySpectrum& impact = k->spectrum[CollisionSpectraFunction::impact];
    EXPECT_GT(diss.total(), 3u) << "the balls bounce more than once";
    for (std::size_t q = 0; q < h.size(); ++q) {
        const double lost = m * g * h[q] * (1.0 - e * e);
        const std::size_t b = binOf(diss, lost);
        ASSERT_EQ(diss.count(b), 1u) << "h " << h[q];
        // 1 %: the restitution of a contact resolved in 50 steps (and gravity acting during
        // it, < 0.1 %); the wall stress test allows the same
        EXPECT_NEAR(diss.energy(b), lost, 0.01 * lost) << "h " << h[q];
        EXPECT_EQ(diss.countAtLeast(b), h.size() - q) << "h " << h[q];
        // no friction: all of it is normal damping
        EXPECT_EQ(normal.count(b), 1u);
        EXPECT_NEAR(normal.energy(b), diss.energy(b), 1e-12 * lost);
        // impact: m g h (gravity over the first step adds < 1e-4 of it)
        const std::size_t bi = binOf(impact, m * g * h[q]);
        EXPECT_EQ(impact.countAtLeast(binOf(impact, 0.9 * m * g * h[q])), h.size() - q);
        EXPECT_EQ(impact.count(bi), 1u) << "h " << h[q];
        EXPECT_NEAR(impact.energy(bi), m * g * h[q], 0.005 * m * g * h[q]) << "h " << h[q];
    }
    EXPECT_EQ(diss.countAtLeast(binOf(diss, 1.1 * m * g * h[2] * (1.0 - e * e))), 0u);
    EXPECT_LT(shear.sum(), 1e-12 * e1);
    // every collision of the run, the resting contacts closed at the end included, adds up to
    // the potential energy the balls lost (they end at rest on the floor)
    double drop = 0.0;
    for (const double hq : h)
        drop += m * g * hq;
    EXPECT_NEAR(diss.sum(), drop, 0.002 * drop);

    // on disk: the spectrum's rate at the lowest first bounce's edge is 3 per window
    const fs::path out = dir / "postProcessing/spectra/0";
    const auto spec = demtest::readRows(out / "spectrum_grain-wall_floor.dat");
    ASSERT_EQ(spec.size(), diss.bins());
    const std::size_t b1 = binOf(diss, e1);
    ASSERT_EQ(spec[b1].size(), 5u);
    EXPECT_NEAR(spec[b1][0], diss.lowerEdge(b1), 1e-9 * e1);
    EXPECT_NEAR(spec[b1][1], 3.0 / s->time(), 1e-6);
    const auto hist = demtest::readRows(out / "histogram_grain-wall_floor.dat");
    ASSERT_EQ(hist.size(), diss.bins());
    EXPECT_EQ(hist[b1][2], 1.0);
    EXPECT_NEAR(hist[b1][3], diss.energy(b1), 1e-9 * e1);
    // the time series: a line per interval from the first collision on (at 0.09 s); the
    // collisions it counts add up
    const auto series = demtest::readRows(out / "grain-wall_floor.dat");
    ASSERT_GE(series.size(), 9u);
    double counted = 0.0;
    for (const auto& row : series)
        counted += row[1];
    EXPECT_EQ(counted, static_cast<double>(diss.total()));
}

TEST(CollisionSpectra, KindsOfCollisionAreKeptApart) {
    // no gravity: ball A flies into wall 'left' at 1 m/s, ball B into wall 'right' at 0.5 m/s,
    // and C and D meet head-on at 1 m/s closing speed. Each kind has its one collision, with
    // 1/2 m* v^2 (1 - e^2) dissipated (m* = m at a wall, m/2 between equal grains).
    const double e = 0.5, r = 0.005;
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e5, e, 0.3);
    s->walls.push_back(
        std::make_unique<PlaneWall>("left", 1, Motion{}, Vec3::Zero(), Vec3::UnitX()));
    s->walls.push_back(
        std::make_unique<PlaneWall>("right", 1, Motion{}, Vec3(1, 0, 0), -Vec3::UnitX()));
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.02, 0, 0));
    s->particles.addSphere(1, 0, r, 2500.0, Vec3(0.98, 0, 0));
    s->particles.addSphere(2, 0, r, 2500.0, Vec3(0.48, 0.5, 0));
    s->particles.addSphere(3, 0, r, 2500.0, Vec3(0.52, 0.5, 0));
    s->particles.v[0] = Vec3(-1.0, 0, 0);
    s->particles.v[1] = Vec3(0.5, 0, 0);
    s->particles.v[2] = Vec3(0.5, 0, 0);
    s->particles.v[3] = Vec3(-0.5, 0, 0);
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.001;
    s->initialise();
    const double m = s->particles.mass[0];
    auto f = spectraFunction("{type: collisionSpectra, interval: 0.02, energyRange: [1e-9, 1]}");
    runAndEnd(*s, f, demtest::freshDir("collisionSpectra_kinds"), 0.06);

    const std::vector<std::tuple<std::string, double, double>> expect = {
        {"grain-wall_left", m, 1.0}, {"grain-wall_right", m, 0.5}, {"grain-grain", 0.5 * m, 1.0}};
    for (const auto& [name, mStar, v] : expect) {
        const auto* k = f.kind(name);
        ASSERT_NE(k, nullptr) << name;
        const EnergySpectrum& diss = k->spectrum[CollisionSpectraFunction::dissipated];
        const EnergySpectrum& impact = k->spectrum[CollisionSpectraFunction::impact];
        ASSERT_EQ(diss.total(), 1u) << name;
        const double lost = 0.5 * mStar * v * v * (1.0 - e * e);
        EXPECT_NEAR(diss.sum(), lost, 0.01 * lost) << name;
        EXPECT_NEAR(impact.sum(), 0.5 * mStar * v * v, 0.005 * 0.5 * mStar * v * v) << name;
        // head-on: nothing tangential
        EXPECT_LT(k->spectrum[CollisionSpectraFunction::shear].sum(), 1e-9 * lost) << name;
    }
}

TEST(CollisionSpectra, BadSettingsNameTheKey) {
    try {
        spectraFunction("{type: collisionSpectra, energyRange: [1, 0.1]}");
        FAIL() << "a reversed energy range was accepted";
    } catch (const CaseError& err) {
        EXPECT_NE(std::string(err.what()).find("energyRange"), std::string::npos) << err.what();
    }
    EXPECT_THROW(spectraFunction("{type: collisionSpectra, binsPerDecade: 0}"), CaseError);
    EXPECT_THROW(spectraFunction("{type: collisionSpectra, bins: 10}"), CaseError);
}

TEST(CollisionSpectra, WithoutIntervalTheSpectraAreWrittenAtTheEnd) {
    // a line every step, but the spectra (synced to disk) once, at the end, with the collision
    // the end closes: a ball dropped from 1 mm bounces, then rests on the floor
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 1e5, 0.1, 0.0);
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    s->particles.addSphere(0, 0, 0.005, 2500.0, Vec3(0, 0, 0.006));
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.001;
    s->initialise();
    auto f = spectraFunction("{type: collisionSpectra}");
    const fs::path dir = demtest::freshDir("collisionSpectra_noInterval");
    runAndEnd(*s, f, dir, 0.05);
    const fs::path out = dir / "postProcessing/spectra/0";
    const auto series = demtest::readRows(out / "grain-wall_floor.dat");
    EXPECT_GT(series.size(), 100u);
    const auto hist = demtest::readRows(out / "histogram_grain-wall_floor.dat");
    double counted = 0.0;
    for (const auto& row : hist)
        counted += row[2];
    const EnergySpectrum& diss =
        f.kind("grain-wall_floor")->spectrum[CollisionSpectraFunction::dissipated];
    EXPECT_GE(diss.total(), 2u) << "a bounce, and the resting contact closed at the end";
    EXPECT_EQ(counted + static_cast<double>(diss.below() + diss.above()),
              static_cast<double>(diss.total()))
        << "the resting contact, closed at the end";
}

TEST(CollisionSpectra, DissipationFieldPutsTheEnergyWhereTheBallsLand) {
    // the three dropped balls of the first test, with a field of cells along the floor: each
    // ball's cell takes what its bounces dissipate, m g h in all (it ends at rest), no other
    // cell takes anything
    const double e = 0.3, g = 9.81, r = 0.005;
    const std::vector<double> h = {0.04, 0.08, 0.16};
    auto s = droppedBalls(e, g, r, h);
    const double m = s->particles.mass[0];
    auto f = spectraFunction("{type: collisionSpectra, interval: 0.05, field: {cells: {type: box, "
                             "min: [-0.005, -0.01, -0.005], max: [0.115, 0.01, 0.015], "
                             "divisions: [12, 1, 2]}}}");
    const fs::path dir = demtest::freshDir("collisionSpectra_field");
    runAndEnd(*s, f, dir, 0.5);
    ASSERT_NE(f.field(), nullptr);
    const DissipationField& field = *f.field();
    for (int c = 0; c < field.grid().cellCount(); ++c) {
        const int ball = c < 12 && c % 5 == 0 ? c / 5 : -1; // cells 0, 5, 10 of the floor row
        const double want = ball >= 0 ? m * g * h[static_cast<std::size_t>(ball)] : 0.0;
        EXPECT_NEAR(field.energyWritten(c), want, 0.002 * m * g * h[2]) << "cell " << c;
    }
    EXPECT_TRUE(fs::exists(dir / "postProcessing/spectra/0/spectra_field.xdmf"));
    EXPECT_TRUE(fs::exists(dir / "postProcessing/spectra/0/spectra_field_000000.h5"));
}
