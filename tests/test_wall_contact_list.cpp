// ctest-label: unit
// The wall candidate list: no contact can start unseen between rebuilds, history follows its
// particle by id through re-ordering, and walls whose shape moves are searched every step.
#include "walls/WallContactList.hpp"
#include "motions/RotationMotion.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

using namespace dem;

namespace {

WallContactList::Walls someWalls() {
    WallContactList::Walls w;
    w.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Zero(), Vec3::Constant(0.05)));
    w.push_back(std::make_unique<CylinderWall>("drum", 1, Motion{}, Vec3(0.025, 0.025, 0),
                                               Vec3::UnitZ(), 0.024, 0.05, true));
    w.push_back(std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3(0, 0, 0.01), Vec3::UnitZ()));
    return w;
}

ParticleStore cloud(std::size_t n, unsigned seed) {
    ParticleStore p;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i)
        p.addSphere(static_cast<ParticleId>(100 + 7 * i), 0, 0.001 + 0.002 * u(rng), 1000,
                    Vec3(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)));
    return p;
}

std::set<std::pair<std::uint32_t, std::int32_t>> candidateSet(const WallContactList& l) {
    std::set<std::pair<std::uint32_t, std::int32_t>> s;
    for (const WallCandidate& c : l.candidates())
        s.insert({c.particle, c.wall});
    return s;
}

} // namespace

TEST(WallContactList, EveryContactWithinHalfASkinOfMotionIsACandidate) {
    ParticleStore p = cloud(4000, 3);
    const auto walls = someWalls();
    const double skin = 0.0005;
    WallContactList list;
    list.build(p, walls, skin);
    const auto cand = candidateSet(list);
    EXPECT_LT(cand.size(), 3 * p.size()) << "the list must hold only particles near walls";
    // move every particle by up to half a skin, in a random direction, then look for contacts
    std::mt19937_64 rng(8);
    std::normal_distribution<double> nd(0, 1);
    std::size_t contacts = 0;
    WallTouch t[Wall::kMaxTouches];
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 dir = Vec3(nd(rng), nd(rng), nd(rng)).normalized();
        p.x[i] += 0.4999 * skin * dir;
        for (std::size_t w = 0; w < walls.size(); ++w)
            if (walls[w]->touchesOf(p, i, t) > 0) {
                ++contacts;
                EXPECT_TRUE(cand.count({static_cast<std::uint32_t>(i), static_cast<int>(w)}))
                    << "particle " << i << " touches wall " << w << " but is no candidate";
            }
    }
    EXPECT_GT(contacts, 200u);
}

TEST(WallContactList, HistoryFollowsParticlesThroughReordering) {
    ParticleStore p = cloud(2000, 5);
    const auto walls = someWalls();
    WallContactList list;
    list.build(p, walls, 0.0005);
    // give every candidate's first slot a spring tagged with (id, wall)
    std::size_t tagged = 0;
    for (WallCandidate& c : list.candidates()) {
        c.touch[0].element = 3;
        c.touch[0].history.tangentialSpring =
            Vec3(static_cast<double>(c.id), static_cast<double>(c.wall), 1.0);
        ++tagged;
    }
    ASSERT_GT(tagged, 100u);
    std::vector<std::size_t> order(p.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = order.size() - 1 - k;
    p.reorder(order);
    list.build(p, walls, 0.0005);
    std::size_t found = 0;
    for (const WallCandidate& c : list.candidates()) {
        EXPECT_EQ(c.id, p.id[c.particle]);
        EXPECT_EQ(c.touch[0].element, 3);
        EXPECT_EQ(c.touch[0].history.tangentialSpring,
                  Vec3(static_cast<double>(c.id), static_cast<double>(c.wall), 1.0));
        ++found;
    }
    EXPECT_EQ(found, tagged);
    // and by id through a save/restore (restart) on a fresh list
    WallContactList fresh;
    fresh.build(p, walls, 0.0005);
    fresh.restoreContacts(list.saveContacts());
    for (const WallCandidate& c : fresh.candidates())
        EXPECT_EQ(c.touch[0].history.tangentialSpring.x(), static_cast<double>(c.id));
}

TEST(WallContactList, TiltingPlaneIsSearchedEveryStep) {
    // a plane turning about an axis in its own plane sweeps through space: a particle it reaches
    // after the last rebuild must be found without one
    ParticleStore p;
    p.addSphere(1, 0, 0.001, 1000, Vec3(0.05, 0, 0.004)); // 3 mm above the floor at x = 0.05
    Motion m = rotationMotion(Vec3::Zero(), Vec3::UnitY(), -1.0); // the +x side lifts
    WallContactList::Walls walls;
    walls.push_back(std::make_unique<PlaneWall>("tilt", 1, m, Vec3::Zero(), Vec3::UnitZ()));
    ASSERT_TRUE(walls[0]->shapeMoves());
    WallContactList list;
    list.build(p, walls, 0.0001);
    EXPECT_TRUE(list.candidates().empty());
    walls[0]->setTime(0.05); // lifted by 0.05 * tan(0.05) = 2.5 mm: now 0.5 mm short
    list.refreshMoving(p, walls);
    EXPECT_TRUE(list.candidates().empty());
    walls[0]->setTime(0.07); // 3.5 mm: overlapping by 0.5 mm
    list.refreshMoving(p, walls);
    ASSERT_EQ(list.candidates().size(), 1u);
    EXPECT_EQ(list.candidates()[0].particle, 0u);
    // a plane turning about its own normal stays where it is
    m.axis = Vec3::UnitZ();
    PlaneWall spin("spin", 1, m, Vec3::Zero(), Vec3::UnitZ());
    EXPECT_FALSE(spin.shapeMoves());
}
