// ctest-label: unit
// Contact events (sim/ContactEvents.hpp): an observer sees each collision of a binary impact
// with the impulse, impact speed, duration, peak force and energy loss that the linear
// spring-dashpot predicts in closed form; a bounce on a wall likewise; the energy each event
// reports adds up to the energy books; and watching a run does not change it.
#include "TestSupport.hpp"

#include "sim/ContactEvents.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace {

/// Keeps everything it is shown.
struct Recorder final : ContactObserver {
    bool pairs = true, walls = true, collisions = true;
    std::vector<Collision> ended;
    std::size_t events = 0, pairEvents = 0, wallEvents = 0;
    double dissipated = 0.0; ///< summed over every event, J
    bool wantsPairContacts() const override { return pairs; }
    bool wantsWallContacts() const override { return walls; }
    bool wantsCollisions() const override { return collisions; }
    void contacts(const Simulation& sim, const std::vector<ContactEvent>& ev) override {
        for (const ContactEvent& e : ev) {
            ++events;
            (e.wall >= 0 ? wallEvents : pairEvents) += 1;
            dissipated += e.dissipated(sim.dt);
        }
    }
    void collisionsEnded(const Simulation&, const std::vector<Collision>& c) override {
        ended.insert(ended.end(), c.begin(), c.end());
    }
};

// The linear spring-dashpot's damped oscillator, of effective mass m and stiffness k, for a
// coefficient of restitution e: contact time t_c = pi / omega_d, omega_d = omega_0 sqrt(1 -
// zeta^2), zeta = -ln e / sqrt(pi^2 + ln^2 e).
double contactTime(double k, double m, double e) {
    const double le = std::log(e), zeta = -le / std::sqrt(kPi * kPi + le * le);
    return kPi / (std::sqrt(k / m) * std::sqrt(1.0 - zeta * zeta));
}

} // namespace

TEST(ContactEvents, HeadOnImpactIsOneCollisionWithTheOscillatorsImpulseAndLoss) {
    for (const double e : {1.0, 0.6}) {
        auto s = demtest::makeSim(2500.0);
        const double kn = 2e4, r = 0.005, v0 = 0.8;
        demtest::setLinearLaw(*s, kn, e, 0.3);
        s->particles.addSphere(1, 0, r, 2500.0, Vec3(-r - 1e-4, 0, 0), Vec3(v0, 0, 0));
        s->particles.addSphere(2, 0, r, 2500.0, Vec3(r + 1e-4, 0, 0), Vec3(-v0, 0, 0));
        const double m = s->particles.mass[0], mEff = 0.5 * m, vRel = 2 * v0;
        const double tc = contactTime(kn, mEff, e);
        s->dt = tc / 200.0;
        s->skin = 0.001;
        Recorder rec;
        s->addObserver(&rec);
        s->initialise();
        while (s->time() < 3.0 * tc)
            s->step();
        s->closeCollisions();
        ASSERT_EQ(rec.ended.size(), 1u) << "e " << e;
        const Collision& c = rec.ended[0];
        EXPECT_EQ(c.idI, 1);
        EXPECT_EQ(c.idJ, 2);
        EXPECT_EQ(c.wall, -1);
        // the speed at the first step in contact: still v_rel (no force before it), to the
        // part of a step the springs have already pushed
        EXPECT_NEAR(c.impactSpeed, vRel, vRel * 2.0 * kPi / 200.0) << "e " << e;
        // the whole momentum exchange, m* (1 + e) v_rel
        EXPECT_NEAR(c.normalImpulse, mEff * (1.0 + e) * vRel, 5e-3 * mEff * vRel) << "e " << e;
        // in contact for t_c, to a step at each end
        EXPECT_NEAR(c.end - c.start, tc, 2.0 * s->dt) << "e " << e;
        // the energy the dashpot took: 1/2 m* v_rel^2 (1 - e^2)
        const double lost = 0.5 * mEff * vRel * vRel * (1.0 - e * e);
        EXPECT_NEAR(c.dissipated(), lost, 0.01 * 0.5 * mEff * vRel * vRel) << "e " << e;
        EXPECT_NEAR(c.normalDamping, lost, 0.01 * 0.5 * mEff * vRel * vRel) << "e " << e;
        EXPECT_EQ(c.friction, 0.0) << "a head-on impact does not slide";
        if (e == 1.0) { // the undamped peak: k x_max = v_rel sqrt(k m*)
            EXPECT_NEAR(c.peakNormalForce, vRel * std::sqrt(kn * mEff),
                        1e-3 * vRel * std::sqrt(kn * mEff));
        }
        // and the rebound speed that the impulse implies is the one the particles have
        EXPECT_NEAR(s->particles.v[1].x() - s->particles.v[0].x(), e * vRel, 5e-3 * vRel);
        EXPECT_EQ(rec.wallEvents, 0u);
    }
}

TEST(ContactEvents, BounceOnAWallIsACollisionWithThatWall) {
    auto s = demtest::makeSim(2500.0);
    const double kn = 1e4, r = 0.004, v0 = 1.2, e = 0.5;
    demtest::setLinearLaw(*s, kn, e, 0.3);
    s->walls.push_back(
        std::make_unique<PlaneWall>("floor", 1, Motion{}, Vec3::Zero(), Vec3::UnitZ()));
    s->particles.addSphere(7, 0, r, 2500.0, Vec3(0, 0, r + 1e-4), Vec3(0, 0, -v0));
    const double m = s->particles.mass[0];
    const double tc = contactTime(kn, m, e);
    s->dt = tc / 100.0;
    s->skin = 0.001;
    Recorder rec;
    rec.pairs = false;
    s->addObserver(&rec);
    s->initialise();
    while (s->time() < 3.0 * tc)
        s->step();
    ASSERT_EQ(rec.ended.size(), 1u) << "ended when the sphere left the floor";
    const Collision& c = rec.ended[0];
    EXPECT_EQ(c.idI, 7);
    EXPECT_EQ(c.idJ, -1);
    EXPECT_EQ(c.wall, 0);
    EXPECT_EQ(c.materialJ, 1);
    EXPECT_NEAR(c.normalImpulse, m * (1.0 + e) * v0, 1e-2 * m * v0);
    EXPECT_NEAR(c.dissipated(), 0.5 * m * v0 * v0 * (1.0 - e * e), 0.01 * 0.5 * m * v0 * v0);
    EXPECT_NEAR(c.firstPoint.z(), 0.0, 1e-4) << "the contact point lies on the floor";
    EXPECT_EQ(rec.pairEvents, 0u);
}

TEST(ContactEvents, EventEnergiesAddUpToTheEnergyBooksAndWatchingChangesNothing) {
    // a boxed gas with friction: what every event reports dissipated, summed, is the books'
    // dissipation; and the same run with and without an observer (of pairs and walls, which
    // takes the recording pair loop instead of the batched one) ends in the same bits
    auto run = [](bool watch, bool energy, double rolling, Recorder& rec) {
        auto s = demtest::makeSim(2500.0);
        demtest::setLinearLaw(*s, 5e3, 0.5, 0.4, rolling);
        demtest::fillBoxedGas(*s, 0.04, {{0.004, 150}}, 3, 0.5, 200.0);
        s->dt = s->minCollisionTime(1.0) / 30.0;
        s->skin = 0.0005;
        s->trackEnergy = energy;
        if (watch) s->addObserver(&rec);
        s->initialise();
        for (int k = 0; k < 600; ++k)
            s->step();
        return s;
    };
    Recorder rec, unused;
    const auto books = run(true, true, 0.02, rec);
    const double dissipated = books->tally().dissipated();
    ASSERT_GT(books->tally().rolling, 0.0);
    EXPECT_GT(rec.pairEvents, 100u);
    EXPECT_GT(rec.wallEvents, 10u);
    EXPECT_NEAR(rec.dissipated, dissipated, 1e-9 * dissipated);
    EXPECT_GT(rec.ended.size(), 50u);

    Recorder watching;
    const auto watched = run(true, false, 0.0, watching);
    const auto alone = run(false, false, 0.0, unused);
    EXPECT_EQ(watched->particles.x, alone->particles.x);
    EXPECT_EQ(watched->particles.v, alone->particles.v);
    EXPECT_EQ(watched->particles.omega, alone->particles.omega);
    EXPECT_TRUE(alone->contactEvents().empty()) << "no observer: no events are made";
    EXPECT_GT(watching.events, 1000u);

    // With rolling resistance the batched loop rounds the couple differently (-mu R F / |w|
    // times w, against -mu R F times w / |w| in the recording loop the energy books use too),
    // so a watched run agrees with an unwatched one to round-off there, not to the bit.
    Recorder rolling;
    const auto watchedRolling = run(true, false, 0.02, rolling);
    const auto aloneRolling = run(false, false, 0.02, unused);
    double dx = 0.0;
    for (std::size_t i = 0; i < aloneRolling->particles.size(); ++i)
        dx = std::max(dx, (watchedRolling->particles.x[i] - aloneRolling->particles.x[i]).norm());
    EXPECT_LT(dx, 1e-12) << "m, after 600 steps";
}
