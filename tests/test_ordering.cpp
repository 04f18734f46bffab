// ctest-label: unit, 2 cores
// The memory order of the particles (periodic spatial sort) does not change the dynamics beyond
// round-off: contact history follows particles by id and keeps its orientation, wall history
// moves with its particle. The number of OpenMP threads changes nothing at all: every load is
// summed in one order whichever thread computed it (Simulation::pairContacts).
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <map>

using namespace dem;

namespace {

/// A frictional, rolling-resistant gas in a box under gravity, run for `steps`; returns each
/// particle's final position by id.
std::map<ParticleId, Vec3> run(std::int64_t sortInterval, int threads, int steps,
                               bool energyBooks = false) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.7, 0.5, 0.02);
    demtest::fillBoxedGas(*s, 0.04, {{0.004, 200}}, 9, 0.5);
    s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / 30;
    s->skin = 0.0002; // rebuild (and with sortInterval 1, re-order) often
    s->sortInterval = sortInterval;
    s->minParticlesPerThread = 1;         // 200 particles: use every thread asked for
    s->neighbourList().rowsPerBlock = 16; // a dozen blocks for the threads to share
    s->trackEnergy = energyBooks;         // the scalar pair loop instead of the batched one
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    s->initialise();
    std::size_t wallTouches = 0;
    for (int k = 0; k < steps; ++k) {
        s->step();
        wallTouches += s->contactStats().wallContacts;
    }
    omp_set_num_threads(before);
    EXPECT_GT(s->neighbourList().builds(), 20u);
    EXPECT_GT(wallTouches, 1000u);
    std::map<ParticleId, Vec3> out;
    for (std::size_t i = 0; i < s->particles.size(); ++i)
        out[s->particles.id[i]] = s->particles.x[i];
    return out;
}

double maxDifference(const std::map<ParticleId, Vec3>& a, const std::map<ParticleId, Vec3>& b) {
    double d = 0;
    for (const auto& [id, x] : a)
        d = std::max(d, (x - b.at(id)).norm());
    return d;
}

} // namespace

TEST(Ordering, SpatialSortDoesNotChangeDynamics) {
    // sorting changes only the order of force summation: trajectories agree to round-off
    // amplified over the run (well below a micrometre for 4 mm grains)
    const auto unsorted = run(0, 1, 3000);
    const auto sorted = run(1, 1, 3000);
    EXPECT_LT(maxDifference(unsorted, sorted), 1e-9);
}

TEST(Ordering, ThreadCountDoesNotChangeDynamics) {
    // bit for bit, over thousands of steps of a chaotic gas that would amplify any difference in
    // the order of a sum: the batched pair loop (blocks handed out as threads come free) and the
    // scalar loop of runs with energy books
    for (const bool books : {false, true}) {
        const auto one = run(1000, 1, 3000, books);
        for (const int threads : {2, 3}) {
            const auto more = run(1000, threads, 3000, books);
            EXPECT_EQ(maxDifference(one, more), 0.0)
                << threads << " threads, energy books " << books;
        }
    }
}
