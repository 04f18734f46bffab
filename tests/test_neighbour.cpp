// ctest-label: unit
// The hierarchical-grid neighbour list finds exactly the pairs a brute-force search finds,
// for monodisperse and 10:1 polydisperse packings, and keeps contact history across rebuilds.
#include "neighbour/NeighbourList.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace dem;

namespace {

ParticleStore randomCloud(std::size_t n, double rMin, double rMax, double box, unsigned seed) {
    ParticleStore p;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i) {
        // log-uniform radii so that both ends of a wide range are populated
        const double r = rMin * std::pow(rMax / rMin, u(rng));
        p.addSphere(static_cast<ParticleId>(i), 0, r, 1000,
                    Vec3(box * u(rng), box * u(rng), box * u(rng)));
    }
    return p;
}

std::set<std::pair<std::size_t, std::size_t>> listPairs(const NeighbourList& nl) {
    std::set<std::pair<std::size_t, std::size_t>> s;
    const auto& off = nl.offsets();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (auto k = off[i]; k < off[i + 1]; ++k) {
            const std::size_t j = nl.neighbours()[k];
            EXPECT_TRUE(s.insert({std::min(i, j), std::max(i, j)}).second) << "duplicate pair";
        }
    return s;
}

std::set<std::pair<std::size_t, std::size_t>> brutePairs(const ParticleStore& p, double skin) {
    std::set<std::pair<std::size_t, std::size_t>> s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const double c = p.radius[i] + p.radius[j] + skin;
            if ((p.x[i] - p.x[j]).squaredNorm() < c * c) s.insert({i, j});
        }
    return s;
}

} // namespace

class NeighbourBruteForce : public ::testing::TestWithParam<double> {};

TEST_P(NeighbourBruteForce, SamePairsAsBruteForce) {
    const double ratio = GetParam();
    const ParticleStore p = randomCloud(3000, 0.001, 0.001 * ratio, 0.08, 11);
    NeighbourList nl;
    const double skin = 0.0003;
    nl.build(p, skin);
    const auto got = listPairs(nl);
    const auto want = brutePairs(p, skin);
    EXPECT_GT(want.size(), 100u);
    EXPECT_EQ(got, want);
}
INSTANTIATE_TEST_SUITE_P(SizeRatios, NeighbourBruteForce, ::testing::Values(1.0, 3.0, 10.0, 20.0));

TEST(NeighbourList, HistorySurvivesRebuildAndReordering) {
    ParticleStore p = randomCloud(500, 0.002, 0.004, 0.03, 5);
    NeighbourList nl;
    nl.build(p, 0.001);
    // mark every pair touching with a history tagged by its ids; the spring is directional
    // (i relative to j), so it is written in the (smaller id -> larger id) sense and must come
    // back reversed for pairs listed the other way round after the re-order
    const auto off = nl.offsets();
    for (std::size_t i = 0; i + 1 < off.size(); ++i)
        for (auto k = off[i]; k < off[i + 1]; ++k) {
            const auto j = nl.neighbours()[k];
            const double sense = p.id[i] < p.id[j] ? 1.0 : -1.0;
            nl.history()[k].tangentialSpring =
                sense * Vec3(static_cast<double>(std::min(p.id[i], p.id[j])),
                             static_cast<double>(std::max(p.id[i], p.id[j])), 1.0);
        }
    // reverse the particle order, then rebuild
    std::vector<std::size_t> order(p.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = order.size() - 1 - k;
    p.reorder(order);
    nl.build(p, 0.001);
    std::size_t checked = 0, flipped = 0;
    const auto off2 = nl.offsets();
    for (std::size_t i = 0; i + 1 < off2.size(); ++i)
        for (auto k = off2[i]; k < off2[i + 1]; ++k) {
            const auto j = nl.neighbours()[k];
            const auto& h = nl.history()[k];
            ASSERT_TRUE(h.carriesState());
            const double sense = p.id[i] < p.id[j] ? 1.0 : -1.0;
            EXPECT_EQ(sense * h.tangentialSpring.x(),
                      static_cast<double>(std::min(p.id[i], p.id[j])));
            EXPECT_EQ(sense * h.tangentialSpring.y(),
                      static_cast<double>(std::max(p.id[i], p.id[j])));
            flipped += sense < 0;
            ++checked;
        }
    EXPECT_GT(checked, 100u);
    EXPECT_GT(flipped, 0u); // the reversal really listed pairs the other way round
}

TEST(NeighbourList, RebuildTriggeredByHalfSkinDisplacement) {
    ParticleStore p = randomCloud(10, 0.001, 0.001, 0.01, 1);
    NeighbourList nl;
    nl.build(p, 0.001);
    EXPECT_FALSE(nl.needsRebuild(p));
    p.x[3].x() += 0.00049;
    EXPECT_FALSE(nl.needsRebuild(p));
    p.x[3].x() += 0.00002;
    EXPECT_TRUE(nl.needsRebuild(p));
}

// The rebuild on several threads (each a contiguous range of rows) gives the one-thread list:
// the same offsets, neighbours and expected work, and the history carried onto the same pairs.
TEST(NeighbourList, ThreadedRebuildGivesTheOneThreadList) {
    ParticleStore p = randomCloud(6000, 0.001, 0.003, 0.06, 9);
    NeighbourList one, three;
    one.build(p, 0.0005, 1);
    three.build(p, 0.0005, 3);
    ASSERT_GT(one.nPairs(), 5000u);
    // tag every pair by its ids, in both lists alike
    for (NeighbourList* nl : {&one, &three}) {
        const auto& off = nl->offsets();
        for (std::size_t i = 0; i + 1 < off.size(); ++i)
            for (auto k = off[i]; k < off[i + 1]; ++k)
                nl->history()[k].tangentialSpring =
                    Vec3(static_cast<double>(p.id[i]),
                         static_cast<double>(p.id[nl->neighbours()[k]]), 1.0);
    }
    // move the particles a little and rebuild both: the history must follow in both alike
    std::mt19937_64 rng(4);
    std::normal_distribution<double> nd(0, 0.0002);
    for (Vec3& x : p.x)
        x += Vec3(nd(rng), nd(rng), nd(rng));
    one.build(p, 0.0005, 1);
    three.build(p, 0.0005, 3);
    EXPECT_EQ(one.offsets(), three.offsets());
    EXPECT_EQ(one.neighbours(), three.neighbours());
    EXPECT_EQ(one.rowWork(), three.rowWork());
    ASSERT_EQ(one.history().size(), three.history().size());
    std::size_t carried = 0;
    for (std::size_t k = 0; k < one.history().size(); ++k) {
        EXPECT_EQ(one.history()[k].tangentialSpring, three.history()[k].tangentialSpring);
        carried += one.history()[k].carriesState();
    }
    EXPECT_GT(carried, 3000u);
    EXPECT_EQ(listPairs(three), brutePairs(p, 0.0005));
}
