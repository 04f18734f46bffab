// ctest-label: unit
// Neither the memory order of the particles (periodic spatial sort) nor the number of OpenMP
// threads changes the dynamics beyond round-off: contact history follows particles by id and
// keeps its orientation, wall history moves with its particle.
#include "TestSupport.hpp"

#include "creation/ParticleCreation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <map>

using namespace dem;

namespace {

/// A frictional, rolling-resistant gas in a box under gravity, run for `steps`; returns each
/// particle's final position by id.
std::map<ParticleId, Vec3> run(std::int64_t sortInterval, int threads, int steps) {
    auto s = demtest::makeSim(2500.0);
    demtest::setLinearLaw(*s, 1e4, 0.7, 0.5, 0.02);
    demtest::fillBoxedGas(*s, 0.04, {{0.004, 200}}, 9, 0.5);
    s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / 30;
    s->skin = 0.0002; // rebuild (and with sortInterval 1, re-order) often
    s->sortInterval = sortInterval;
    s->minParticlesPerThread = 1; // 200 particles: use every thread asked for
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
    const auto one = run(1000, 1, 3000);
    const auto two = run(1000, 2, 3000);
    EXPECT_LT(maxDifference(one, two), 1e-9);
}
