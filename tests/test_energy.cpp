// ctest-label: validation
// Energy invariants: an elastic frictionless gas keeps its energy; with damping and friction the
// books (energy left + dissipated) close.
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace dem;

namespace {

/// N spheres in a box at random positions with random velocities of rms speed 1 m/s.
std::unique_ptr<Simulation> gas(double e, double mu, double stepsPerCollision, bool gravity,
                                double rolling = 0.0) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, e, mu, rolling);
    demtest::fillBoxedGas(*s, 0.06, {{0.005, 300}}, 3, 1.0 / std::sqrt(3.0), 100.0);
    if (gravity) s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / stepsPerCollision;
    s->skin = 0.001;
    return s;
}

} // namespace

/// Relative energy drift of the elastic, frictionless gas over 1e5 steps.
double elasticDrift(double stepsPerCollision, int* collisions) {
    auto s = gas(1.0, 0.0, stepsPerCollision, false);
    s->initialise();
    const double E0 = s->energy().total();
    *collisions = 0;
    for (int k = 0; k < 100000; ++k) {
        s->step();
        *collisions += s->contactStats().contacts > 0;
    }
    EXPECT_LT(s->tally().dissipated(), 1e-12 * E0);
    return std::abs(s->energy().total() - E0) / E0;
}

TEST(EnergyConservation, ElasticFrictionlessGasKeepsEnergy) {
    // Velocity Verlet conserves energy to second order in dt: the drift falls ~4x when the step
    // halves, and at t_c/100 stays below 1e-4 over 1e5 steps.
    int c50 = 0, c100 = 0;
    const double d50 = elasticDrift(50, &c50);
    const double d100 = elasticDrift(100, &c100);
    EXPECT_GT(c100, 1000); // it really was a gas with collisions
    EXPECT_LT(d100, 1e-4) << "drift at t_c/100";
    EXPECT_LT(d50, 5e-4) << "drift at t_c/50";
    EXPECT_LT(d100, 0.5 * d50) << "not converging: " << d50 << " -> " << d100;
}

TEST(EnergyConservation, DampedFrictionalBudgetCloses) {
    // With damping, friction and rolling resistance: energy left + energy dissipated stays at
    // the initial energy. The dissipation is booked exactly; what remains is the integrator's
    // truncation error at contact on- and offset, first order in dt (see
    // docs/models/energyBudget.md).
    auto s = gas(0.7, 0.4, 100, true, 0.01);
    s->initialise();
    const double E0 = s->energy().total();
    double worst = 0.0;
    for (int k = 0; k < 100000; ++k) {
        s->step();
        if (k % 1000 == 0) {
            const EnergyBudget b = s->energy();
            worst = std::max(worst, std::abs(b.total() + b.tally.dissipated() - E0) / E0);
        }
    }
    const EnergyBudget b = s->energy();
    // most of the energy was lost, through every channel
    EXPECT_LT(b.translational + b.rotational, 0.5 * E0);
    EXPECT_GT(b.tally.normalDamping, 0.0);
    EXPECT_GT(b.tally.tangentialDamping, 0.0);
    EXPECT_GT(b.tally.friction, 0.0);
    EXPECT_GT(b.tally.rolling, 0.0);
    EXPECT_LT(worst, 1e-3) << "worst relative imbalance over the run";
    std::printf("damped budget: worst relative imbalance %.3e, dissipated %.3e of %.3e J\n", worst,
                b.tally.dissipated(), E0);
}
