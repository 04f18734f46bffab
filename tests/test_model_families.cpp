// ctest-label: unit
// The families a user chooses by name are tables (docs/ARCHITECTURE.md): an unknown name lists
// every name of the table, from the table itself; and the entries added as one file plus one
// row each work: the 'rocking' motion turns as its formula says, the 'plate' wall carries a
// sphere on it and lets one beside it fall past, 'regionMass' counts what a region holds.
#include "TestSupport.hpp"

#include "case/WallTypeTable.hpp"
#include "core/Error.hpp"
#include "creation/Region.hpp"
#include "creation/SizeDistribution.hpp"
#include "functions/FunctionObjectTable.hpp"
#include "io/Dict.hpp"
#include "laws/ContactLawTable.hpp"
#include "motions/MotionTable.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>

using namespace dem;
namespace fs = std::filesystem;

namespace {

Dict dictOf(const std::string& yaml) {
    return Dict(YAML::Load(yaml), "test.yaml", "test");
}

/// The message of the CaseError that f throws ("" if none).
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const CaseError& e) {
        return e.what();
    }
    return "";
}

template <class Table> void expectListsEveryName(const std::string& message, const Table& t) {
    ASSERT_FALSE(message.empty()) << "an unknown name was accepted";
    for (const auto& row : t) {
        const std::string name = [&] {
            if constexpr (std::is_same_v<std::decay_t<decltype(row)>,
                                         std::pair<std::string, ContactLawFactory>>)
                return row.first;
            else
                return std::string(row.name);
        }();
        EXPECT_NE(message.find(name), std::string::npos) << "'" << name << "' in: " << message;
    }
}

/// A wall of type `yaml` read through the wall-type table into s.
void readWall(Simulation& s, const std::string& yaml, const fs::path& dir) {
    readWalls(dictOf("walls: [" + yaml + "]"), s, 0.0, dir);
}

} // namespace

TEST(ModelFamilies, UnknownNamesListTheirWholeTable) {
    auto s = demtest::makeSim();
    const fs::path dir = demtest::freshDir("families_unknown");
    expectListsEveryName(
        errorOf([&] { readWall(*s, "{name: w, type: sphereWall, material: wall}", dir); }),
        wallTypeTable());
    expectListsEveryName(errorOf([&] {
                             readWall(*s,
                                      "{name: w, type: plane, material: wall, point: [0, 0, 0], "
                                      "normal: [0, 0, 1], motion: {type: wobble}}",
                                      dir);
                         }),
                         motionTable());
    expectListsEveryName(errorOf([] { Region::read(dictOf("{type: sphere}")); }), regionTable());
    expectListsEveryName(errorOf([] { SizeDistribution::read(dictOf("{distribution: gamma}")); }),
                         sizeDistributionTable());
    expectListsEveryName(errorOf([] { makeFunctionObject("f", dictOf("{type: spectra}")); }),
                         functionObjectTable());
    const Material a{"grain", 2500.0, 1e7, 0.25};
    const Dict law = dictOf("{model: JKR, restitution: 0.5}");
    expectListsEveryName(errorOf([&] { makeContactLaw({law, a, a, 1e-3, 0.01}); }),
                         contactLawTable());
    // a cylinder may only turn about its own axis: its list is the table's rows that do
    const std::string cyl = errorOf([&] {
        readWall(*s,
                 "{name: c, type: cylinder, material: wall, base: [0, 0, 0], axis: [1, 0, 0], "
                 "radius: 0.1, length: 0.1, motion: {type: vibration}}",
                 dir);
    });
    std::string own;
    for (const MotionType& t : motionTable())
        if (t.aboutOwnAxis) own += (own.empty() ? "" : ", ") + std::string(t.name);
    EXPECT_NE(cyl.find("one of: " + own + ", got"), std::string::npos) << cyl;
}

TEST(ModelFamilies, RockingTurnsAsItsFormulaSays) {
    auto s = demtest::makeSim();
    readWall(*s,
             "{name: tray, type: plane, material: wall, point: [0.1, 0, 0], normal: [0, 0, 1], "
             "motion: {type: rocking, amplitude: 12, frequency: 3, phase: 30, axis: [0, 1, 0], "
             "start: 0.05}}",
             demtest::freshDir("families_rocking"));
    ASSERT_EQ(s->walls.size(), 1u);
    const Motion& m = s->walls[0]->motion();
    const double A = 12.0 * kPi / 180.0, w = 2.0 * kPi * 3.0, phi = kPi / 6.0;
    EXPECT_EQ(m.origin, Vec3(0.1, 0, 0)) << "about the plane's own point by default";
    EXPECT_EQ(m.axis, Vec3::UnitY());
    EXPECT_NEAR(m.angleAt(0.0), A * std::sin(phi), 1e-15) << "held before the start";
    EXPECT_EQ(m.angularSpeedAt(0.02), 0.0);
    for (const double t : {0.06, 0.11, 0.37}) {
        EXPECT_NEAR(m.angleAt(t), A * std::sin(w * (t - 0.05) + phi), 1e-14) << t;
        const double h = 1e-7;
        EXPECT_NEAR(m.angularSpeedAt(t), (m.angleAt(t + h) - m.angleAt(t - h)) / (2 * h), 1e-6)
            << t;
    }
    // a plane tipping about an axis in itself sweeps through space
    EXPECT_TRUE(s->walls[0]->shapeMoves());
    EXPECT_FALSE(m.displaces());
}

TEST(ModelFamilies, PlateCarriesWhatIsOnItAndNotWhatIsBesideIt) {
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    const double kn = 1e4, r = 0.003;
    demtest::setLinearLaw(*s, kn, 0.3, 0.5);
    readWall(*s,
             "{name: gate, type: plate, material: wall, corner: [0, 0, 0], edgeA: [0.05, 0, 0], "
             "edgeB: [0, 0.05, 0], cells: 4}",
             demtest::freshDir("families_plate"));
    ASSERT_EQ(s->walls.size(), 1u);
    EXPECT_EQ(s->walls[0]->kind(), "mesh");
    s->particles.addSphere(0, 0, r, 2500.0, Vec3(0.02, 0.03, r + 0.001)); // over the plate
    s->particles.addSphere(1, 0, r, 2500.0, Vec3(0.08, 0.03, r + 0.001)); // beside it
    s->dt = s->minCollisionTime(1.0) / 30.0;
    s->skin = 0.0005;
    s->initialise();
    while (s->time() < 0.3)
        s->step();
    // (the store may have re-ordered them: find them by id)
    const std::size_t on = s->particles.id[0] == 0 ? 0 : 1, beside = 1 - on;
    // at rest on it, pressed in by its weight: z = r - m g / k
    const double sink = s->particles.mass[on] * 9.81 / kn;
    EXPECT_NEAR(s->particles.x[on].z(), r - sink, 0.02 * sink);
    EXPECT_LT(s->particles.v[on].norm(), 1e-3);
    // the other fell freely past the plate's plane: 1/2 g t^2 below where it started
    EXPECT_NEAR(s->particles.x[beside].z(), r + 0.001 - 0.5 * 9.81 * s->time() * s->time(),
                1e-6);
}

TEST(ModelFamilies, RegionMassCountsWhatTheRegionHolds) {
    auto s = demtest::makeSim(2000.0);
    // a 5 x 5 x 5 lattice, 1 cm apart; the region holds the 2 x 3 x 5 at x in {0, 1}, y in {2..4}
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k) {
                const std::size_t n =
                    s->particles.addSphere(25 * i + 5 * j + k, 0, 0.002 + 0.0002 * k, 2000.0,
                                           Vec3(0.01 * i, 0.01 * j, 0.01 * k));
                s->particles.v[n] = Vec3(0.1 * i, 0.0, -0.2);
            }
    const fs::path dir = demtest::freshDir("families_regionMass");
    auto f = makeFunctionObject(
        "holdUp",
        dictOf("{type: regionMass, region: {type: box, min: [-0.005, 0.015, -0.005], max: "
               "[0.015, 0.045, 0.045]}}"));
    s->dt = 1e-4;
    f->start(*s, dir);
    f->maybeExecute(*s, true);
    double mass = 0.0;
    for (std::size_t n = 0; n < s->particles.size(); ++n) {
        const Vec3& x = s->particles.x[n];
        if (x.x() < 0.015 && x.y() > 0.015) mass += s->particles.mass[n];
    }
    std::ifstream in(dir / "postProcessing/holdUp/0/regionMass.dat");
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "# time count mass meanVx meanVy meanVz");
    double t, count, m, vx, vy, vz;
    ASSERT_TRUE(in >> t >> count >> m >> vx >> vy >> vz);
    EXPECT_EQ(count, 30.0);
    EXPECT_NEAR(m, mass, 1e-9 * mass);
    // half of them at x = 0 (vx 0), half at x = 1 cm (vx 0.1), masses alike by column
    EXPECT_NEAR(vx, 0.05, 1e-9);
    EXPECT_NEAR(vz, -0.2, 1e-12);
}
