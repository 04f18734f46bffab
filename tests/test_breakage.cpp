// ctest-label: unit
// Breakage rates by the JK drop-weight model (functions/Breakage): with no gravity a ball
// thrown at speed v onto a plate has the impact energy 1/2 m v^2 exactly (the collision
// tracker gives back the approach speed before the contact acted), so its specific energy is
// v^2/2 J/kg and its t10 A (1 - exp(-b v^2 / 7200)); two equal balls meeting head-on at +-v
// each take half of 1/2 (m/2) (2v)^2, the same v^2/2 per kg; a ball of another class, or of a
// material not listed, books nothing in the class.
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "functions/FunctionObjectTable.hpp"
#include "functions/JkBreakage.hpp"
#include "io/Dict.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>

using namespace dem;
namespace fs = std::filesystem;

namespace {
std::unique_ptr<FunctionObject> function(const std::string& yaml) {
    return makeFunctionObject("breakage",
                              Dict(YAML::Load(yaml), "test.yaml", "functions.breakage"));
}
} // namespace

TEST(Breakage, ThrownBallsGiveTheModelsT10) {
    const double v = 20.0, A = 60.0, b = 2.0, r = 0.01;
    auto s = demtest::makeSim(2700.0);
    demtest::setLinearLaw(*s, 1e6, 0.5, 0.3);
    s->walls.push_back(
        std::make_unique<PlaneWall>("plate", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    // one 20 mm ball onto the plate, and two 10 mm balls head-on far from it
    s->particles.addSphere(0, 0, r, 2700.0, Vec3(0, 0, r + 0.002), Vec3(0, 0, -v));
    s->particles.addSphere(1, 0, 0.5 * r, 2700.0, Vec3(0.5, 0, 0.5), Vec3(v, 0, 0));
    s->particles.addSphere(2, 0, 0.5 * r, 2700.0, Vec3(0.5 + r + 0.004, 0, 0.5), Vec3(-v, 0, 0));
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.002;
    s->initialise();
    auto f = function("{type: breakage, A: 60, b: 2, sizeClasses: [0.015], materials: [grain]}");
    const fs::path dir = demtest::freshDir("breakage_thrown");
    demtest::runWithFunction(*s, *f, dir, 0.002);
    // class dMiddle impacts events eventRate meanEcs meanT10 progenyRate, by the class's label
    std::ifstream in(dir / "postProcessing/breakage/0/classes.dat");
    std::map<std::string, std::vector<double>> byClass;
    for (std::string line; std::getline(in, line);) {
        if (line[0] == '#') continue;
        std::istringstream l(line);
        std::string label;
        l >> label;
        for (double x; l >> x;)
            byClass[label].push_back(x);
    }
    ASSERT_EQ(byClass.size(), 2u);
    const double ecs = 0.5 * v * v / kJoulePerKgPerKWhPerTonne;
    const double t10 = A * (1.0 - std::exp(-b * ecs));
    const double m20 = 2700.0 * 4.0 / 3.0 * kPi * r * r * r;
    for (const auto& [label, row] : byClass) {
        SCOPED_TRACE(label);
        const bool small = label == "lt0.015";
        ASSERT_EQ(row.size(), 7u);
        EXPECT_EQ(row[1], small ? 2 : 1); // impacts: each of the two small balls once
        EXPECT_EQ(row[2], row[1]);        // minEnergy 0: every impact an event
        EXPECT_NEAR(row[4], ecs, 1e-9 * ecs);
        EXPECT_NEAR(row[5], t10, 1e-9 * t10);
        const double mass = small ? 2 * m20 / 8 : m20;
        EXPECT_NEAR(row[6] * s->time(), mass * t10 / 100, 1e-9 * mass * t10 / 100);
    }
}

TEST(Breakage, EnergyShareFollowsTheCompliances) {
    EXPECT_EQ(energyShare(0.0, 1e9), 0.5);
    EXPECT_EQ(energyShare(2e9, 2e9), 0.5);
    // the softer takes more: a rubber-like 1 GPa against 3 GPa takes 3/4
    EXPECT_NEAR(energyShare(1e9, 3e9), 0.75, 1e-15);
    const JkBreakage jk{50.0, 1.0};
    EXPECT_NEAR(jk.t10(1.0), 50.0 * (1.0 - std::exp(-1.0)), 1e-12);
    EXPECT_NEAR(jk.t10(100.0), 50.0, 1e-9); // A is the ceiling
}

TEST(Breakage, BadInputNamesTheKey) {
    EXPECT_THROW(function("{type: breakage, A: 120, b: 1}"), CaseError);
    EXPECT_THROW(function("{type: breakage, A: 50}"), CaseError);
    EXPECT_THROW(function("{type: breakage, A: 50, b: 1, sizeClasses: [0.02, 0.01]}"), CaseError);
    auto s = demtest::makeSim();
    auto f = function("{type: breakage, A: 50, b: 1, materials: [ore]}");
    EXPECT_THROW(f->start(*s, demtest::freshDir("breakage_bad")), CaseError);
}
