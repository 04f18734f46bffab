// ctest-label: unit
// Inlets and outlets: an inlet delivers its mass (or number) rate to within 1 % over a run and
// never creates a particle overlapping another; an outlet removes what crosses it and records
// each removal; the energy books still close with particles coming and going.
#include "TestSupport.hpp"
#include "creation/Inlet.hpp"
#include "creation/Outlet.hpp"
#include "io/Dict.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

using namespace dem;

namespace {

/// A 0.1 x 0.1 m box open at the bottom (a plane outlet at z = 0 takes what falls out), with an
/// inlet near the top raining glass beads of 3-5 mm.
std::unique_ptr<Simulation> rain(double massRate, double numberRate, bool outlet) {
    auto s = demtest::makeSim(2500.0);
    s->gravity = Vec3(0, 0, -9.81);
    demtest::setLinearLaw(*s, 1e4, 0.5, 0.5);
    s->walls.push_back(std::make_unique<PlaneWall>("x0", 1, Motion{}, Vec3::Zero(), Vec3::UnitX()));
    s->walls.push_back(
        std::make_unique<PlaneWall>("x1", 1, Motion{}, Vec3(0.1, 0, 0), -Vec3::UnitX()));
    if (!outlet) // a floor to pile on
        s->walls.push_back(
            std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    InletSpec in;
    in.region = Region::box(Vec3(0, 0, 0.15), Vec3(0.1, 0.1, 0.2));
    in.material = 0;
    in.density = 2500.0;
    const auto file = demtest::freshDir("inlet_sizes") / "sizes.yaml";
    std::ofstream(file) << "d: {distribution: uniform, min: 0.003, max: 0.005}\n";
    in.sizes = SizeDistribution::read(Dict::load(file.string()).sub("d"));
    in.massRate = massRate;
    in.numberRate = numberRate;
    in.velocity = Vec3(0, 0, -0.5);
    s->exchanges.push_back(std::make_unique<Inlet>("feed", in));
    if (outlet) {
        OutletSpec o;
        o.planePoint = Vec3::Zero();
        o.planeNormal = -Vec3::UnitZ();
        s->exchanges.push_back(std::make_unique<Outlet>("out", o));
    }
    s->expectParticle(0, 2500.0 * kPi / 6 * 0.003 * 0.003 * 0.003, 0.0015);
    s->dt = s->minCollisionTime(1.0) / 20.0;
    s->skin = 0.001;
    return s;
}

} // namespace

TEST(Inlet, DeliversItsMassRateWithoutOverlaps) {
    auto s = rain(0.2, 0.0, false);
    s->initialise();
    const Inlet& inlet = static_cast<const Inlet&>(*s->exchanges[0]);
    ParticleId seen = 0;
    std::size_t created = 0;
    const double largest = 2500.0 * kPi / 6 * 1.25e-7;
    while (s->time() < 0.5) {
        s->step();
        const ParticleStore& p = s->particles;
        // particles made this step have not moved yet: none may overlap anything
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.id[i] < seen) continue;
            ++created;
            for (std::size_t j = 0; j < p.size(); ++j) {
                if (j == i) continue;
                ASSERT_GE((p.x[i] - p.x[j]).norm(), p.radius[i] + p.radius[j])
                    << "new particle " << p.id[i] << " at t " << s->time();
            }
        }
        seen = p.nextId();
        // by mass: within one particle (the largest, 5 mm) of what is due, at every step
        ASSERT_NEAR(inlet.deliveredMass(), inlet.due(s->time()), largest) << "t " << s->time();
    }
    EXPECT_GT(created, 500u);
    // so 1 % over the run
    EXPECT_NEAR(inlet.deliveredMass(), 0.2 * s->time(), 0.01 * 0.2 * s->time());
    EXPECT_EQ(static_cast<double>(s->particles.size()), inlet.deliveredCount());
}

TEST(Inlet, NumberRateAndOutletRecordsKeepTheBooks) {
    auto s = rain(0.0, 2000.0, true);
    const auto dir = demtest::freshDir("outlet_records");
    for (auto& e : s->exchanges)
        e->start(*s, dir);
    s->initialise();
    auto balance = [&] {
        const EnergyBudget e = s->energy();
        return e.total() + e.tally.dissipated() - e.tally.wallWork - e.tally.inserted +
               e.tally.removed;
    };
    const double b0 = balance();
    while (s->time() < 0.4)
        s->step();
    const Inlet& inlet = static_cast<const Inlet&>(*s->exchanges[0]);
    const Outlet& outlet = static_cast<const Outlet&>(*s->exchanges[1]);
    EXPECT_NEAR(inlet.deliveredCount(), 2000.0 * s->time(), 1.0);
    // falling 0.15 m from rest at 0.5 m/s takes ~0.13 s: most of the first 0.27 s have left
    EXPECT_GT(outlet.removedCount(), 300.0);
    EXPECT_EQ(inlet.deliveredCount() - outlet.removedCount(),
              static_cast<double>(s->particles.size()));
    for (std::size_t i = 0; i < s->particles.size(); ++i)
        EXPECT_GE(s->particles.x[i].z(), -1e-12) << "nothing below the outlet stays";
    // one record per removal, with masses adding up, ids unique
    std::ifstream in(dir / "postProcessing" / "out" / "0" / "removed.dat");
    std::string header;
    std::getline(in, header);
    double t, id, dEq, mass, rest[11], sum = 0.0;
    std::set<double> ids;
    std::size_t rows = 0;
    while (in >> t >> id >> dEq >> mass) {
        for (double& r : rest)
            in >> r;
        sum += mass, ++rows;
        ids.insert(id);
        EXPECT_NEAR(mass, 2500.0 * kPi / 6 * dEq * dEq * dEq, 1e-8 * mass);
        EXPECT_LE(rest[7], 0.0) << "removed beyond the plane";
    }
    EXPECT_EQ(static_cast<double>(rows), outlet.removedCount());
    EXPECT_EQ(ids.size(), rows);
    EXPECT_NEAR(sum, outlet.removedMass(), 1e-9 * sum); // ten digits in the file
    // energy brought in and carried out is booked: the balance holds
    const double scale = s->tally().inserted;
    EXPECT_NEAR(balance(), b0, 1e-3 * scale);
}
