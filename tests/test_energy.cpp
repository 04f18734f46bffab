// ctest-label: validation
// Energy invariants: an elastic frictionless gas keeps its energy; with damping and friction the
// books (energy left + dissipated) close.
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"
#include "walls/PrimitiveWalls.hpp"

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
    // The drift stays below 1e-4 at t_c/100 and 5e-4 at t_c/50 over 1e5 steps. Its order in dt is
    // asserted on single collisions (ElasticCollisionErrorIsSecondOrder): in this chaotic gas the
    // two steps give unrelated collision sequences, so one run's ratio does not measure the
    // order (over the same 1000 t_c it was 6.6 from t_c/25 to t_c/50 but 1.5 from t_c/50 to
    // t_c/100).
    int c50 = 0, c100 = 0;
    const double d50 = elasticDrift(50, &c50);
    const double d100 = elasticDrift(100, &c100);
    std::printf("elastic gas over 1e5 steps: drift %.3e at t_c/50, %.3e at t_c/100\n", d50, d100);
    EXPECT_GT(c100, 1000); // it really was a gas with collisions
    EXPECT_LT(d100, 1e-4) << "drift at t_c/100";
    EXPECT_LT(d50, 5e-4) << "drift at t_c/50";
}

namespace {

struct CollisionErrors {
    double peak = 0.0;   ///< largest |E - E0| / E0 at any step of any collision
    double netRms = 0.0; ///< rms over the collisions of (E - E0) / E0 once they are apart
};

/// Elastic frictionless collisions of two equal spheres at dt = t_c / stepsPerCollision: 16
/// impact angles from 0.05 to 1.1 rad, each at 8 onset phases within one step.
CollisionErrors collisionErrors(double stepsPerCollision) {
    CollisionErrors out;
    const double r = 0.0025;
    double sum2 = 0.0;
    int n = 0;
    for (int a = 0; a < 16; ++a)
        for (int phase = 0; phase < 8; ++phase) {
            auto s = demtest::makeSim(2500.0);
            demtest::setLinearLaw(*s, 1e4, 1.0, 0.0);
            s->walls.push_back(
                std::make_unique<BoxWall>("box", 1, Vec3::Constant(-0.05), Vec3::Constant(0.05)));
            const double b = 2.0 * r * std::sin(0.05 + 0.07 * a);          // impact parameter
            const double x0 = 0.5 * std::sqrt(4.0 * r * r - b * b) + 1e-4; // 0.2 mm apart
            s->particles.addSphere(0, 0, r, 2500.0, Vec3(-x0, 0, 0));
            s->particles.addSphere(1, 0, r, 2500.0, Vec3(x0, b, 0));
            s->particles.v[0] = Vec3(0.5, 0, 0);
            s->particles.v[1] = Vec3(-0.5, 0, 0);
            s->dt = s->minCollisionTime(1.0) / stepsPerCollision;
            s->skin = 0.001;
            s->particles.x[0].x() -= s->dt * 0.5 * phase / 8.0; // the onset phase: 1/8 step apart
            s->initialise();
            const double E0 = s->energy().total();
            // the contact starts after ~0.7 t_c and lasts ~t_c: apart again within 3 t_c
            for (int k = 0; k < static_cast<int>(3 * stepsPerCollision); ++k) {
                s->step();
                out.peak = std::max(out.peak, std::abs(s->energy().total() - E0) / E0);
            }
            EXPECT_EQ(s->contactStats().contacts, 0u) << "still touching, angle " << a;
            const double net = (s->energy().total() - E0) / E0;
            sum2 += net * net;
            ++n;
        }
    out.netRms = std::sqrt(sum2 / n);
    return out;
}

} // namespace

TEST(EnergyConservation, ElasticCollisionErrorIsSecondOrder) {
    // Velocity Verlet's energy error is second order in dt. Inside a contact the energy
    // oscillates about Verlet's conserved shadow energy by up to (omega dt)^2 / 4 of it: the
    // peak falls 4x when the step halves (measured 3.998 and 4.28). What a collision leaves
    // behind comes from the contact's start and end between steps, each up to (omega dt)^2 / 16
    // of the impact energy with a sign set by the phases; it cancels in part, the more so at
    // coarse steps, so its rms falls 3.7x from t_c/50 to t_c/100 and 2.9x from t_c/100 to
    // t_c/200 (observed order 1.71 over the two; 2.0 from t_c/200 to t_c/800). A first-order
    // error would fall 2x per halving.
    const CollisionErrors e50 = collisionErrors(50), e100 = collisionErrors(100),
                          e200 = collisionErrors(200);
    const double netOrder = 0.5 * std::log2(e50.netRms / e200.netRms);
    std::printf("collisions: peak %.3e, %.3e, %.3e (ratios %.3f, %.3f); net rms %.3e, %.3e, "
                "%.3e (order %.3f) at t_c/50, /100, /200\n",
                e50.peak, e100.peak, e200.peak, e50.peak / e100.peak, e100.peak / e200.peak,
                e50.netRms, e100.netRms, e200.netRms, netOrder);
    EXPECT_GT(e50.peak / e100.peak, 3.5);
    EXPECT_GT(e100.peak / e200.peak, 3.5);
    EXPECT_GT(netOrder, 1.6) << "net error per collision not second order";
    EXPECT_GT(e200.netRms, 0.0); // something to measure: the contacts happened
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

namespace {

/// Relative energy drift of an elastic, frictionless gas of blocky superquadrics (m = 4, aspect
/// up to 1.6) in a box, started on a lattice with random orientations, velocities and spins.
double superquadricGasDrift(double stepsPerCollision, int steps, std::size_t* contacts) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 1.0, 0.0);
    const double L = 0.05;
    s->walls.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Zero(), Vec3::Constant(L)));
    std::mt19937_64 rng(5);
    std::normal_distribution<double> nd(0.0, 1.0 / std::sqrt(3.0));
    const Superquadric grain = Superquadric::uniform(0.0032, 0.0025, 0.002, 4.0);
    const int per = 5; // 125 grains, spacing 10 mm
    for (int a = 0; a < per; ++a)
        for (int b = 0; b < per; ++b)
            for (int c = 0; c < per; ++c) {
                Quat q(nd(rng), nd(rng), nd(rng), nd(rng));
                q.normalize();
                const Vec3 x = (Vec3(a, b, c) + Vec3::Constant(0.5)) * (L / per);
                s->particles.addSuperquadric(s->particles.size(), 0, grain, 2500.0, x, q,
                                             Vec3(nd(rng), nd(rng), nd(rng)),
                                             100.0 * Vec3(nd(rng), nd(rng), nd(rng)));
            }
    s->dt = s->minCollisionTime(1.0) / stepsPerCollision;
    s->skin = 0.001;
    s->initialise();
    const double E0 = s->energy().total();
    *contacts = 0;
    for (int k = 0; k < steps; ++k) {
        s->step();
        *contacts += s->contactStats().contacts - s->contactStats().wallContacts;
        EXPECT_EQ(s->contactStats().shapeUnresolved, 0u);
    }
    EXPECT_LT(s->tally().dissipated(), 1e-12 * E0);
    return std::abs(s->energy().total() - E0) / E0;
}

} // namespace

TEST(EnergyConservation, ElasticFrictionlessSuperquadricGasKeepsEnergy) {
    // Like the sphere gas, but energy also moves between translation and rotation at every
    // off-centre blow. Held to the sphere gas's bounds (measured: 2.3e-5 at t_c/50, 1.0e-6 at
    // t_c/100 over the same 200 t_c). No convergence ratio is asked, for the sphere gas's reason:
    // the two runs' collisions are unrelated, and the ratio swung from 0.6 (t_c/25 to t_c/50) to
    // 23 (t_c/50 to t_c/100).
    std::size_t c100 = 0, c50 = 0;
    const double d50 = superquadricGasDrift(50, 10000, &c50);
    const double d100 = superquadricGasDrift(100, 20000, &c100);
    std::printf("superquadric gas: drift %.3g at t_c/50, %.3g at t_c/100 (%zu, %zu pair-contact "
                "steps)\n",
                d50, d100, c50, c100);
    EXPECT_GT(c100, 2000u); // grains really met one another
    EXPECT_LT(d100, 1e-4) << "drift at t_c/100";
    EXPECT_LT(d50, 5e-4) << "drift at t_c/50";
}
