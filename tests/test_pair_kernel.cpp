// ctest-label: unit
// The pair loop compiled for a law (its evaluate inlined, sim/PairSweep.hpp) gives the same
// forces and torques as the generic loop that calls the law through the vtable.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace dem;

namespace {

/// Forwards to a law but offers no compiled loop, so the simulation takes the generic one.
class ThroughVtable final : public ContactLaw {
  public:
    explicit ThroughVtable(std::unique_ptr<ContactLaw> l) : l_(std::move(l)) {}
    std::string name() const override { return l_->name(); }
    ContactForce evaluate(const ContactGeometry& g, ContactHistory& h, double dt) const override {
        return l_->evaluate(g, h, dt);
    }
    double collisionTime(double m, double r, double v) const override {
        return l_->collisionTime(m, r, v);
    }
    double maxOverlap(double m, double r, double v) const override {
        return l_->maxOverlap(m, r, v);
    }
    std::vector<std::pair<std::string, double>> coefficients() const override {
        return l_->coefficients();
    }

  private:
    std::unique_ptr<ContactLaw> l_;
};

std::unique_ptr<ContactLaw> makeLaw(bool hertz) {
    if (hertz) {
        HertzMindlinParams p;
        p.effYoungs = 5e7;
        p.effShear = 2e7;
        p.common.restitution = 0.6;
        p.common.friction = 0.4;
        p.common.rollingFriction = 0.05;
        return std::make_unique<HertzMindlin>(p);
    }
    LinearSpringDashpotParams p;
    p.kn = 2e4;
    p.common.restitution = 0.6;
    p.common.friction = 0.4;
    p.common.rollingFriction = 0.05;
    return std::make_unique<LinearSpringDashpot>(p);
}

/// A dense, agitated polydisperse bed after some steps; returns force and torque per id.
std::vector<std::pair<Vec3, Vec3>> run(bool hertz, bool generic, bool energy) {
    auto s = demtest::makeSim(2500.0);
    auto law = [&] {
        auto l = makeLaw(hertz);
        return generic ? std::unique_ptr<ContactLaw>(new ThroughVtable(std::move(l)))
                       : std::move(l);
    };
    s->setLaw(0, 0, law());
    s->setLaw(0, 1, law());
    demtest::fillBoxedGas(*s, 0.03, {{0.004, 150}, {0.002, 600}}, 3, 0.3, 100.0);
    s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / 30;
    s->skin = 0.0004;
    s->trackEnergy = energy;
    s->initialise();
    std::size_t evaluated = 0; // contact evaluations over the run
    for (int k = 0; k < 1500; ++k) {
        s->step();
        evaluated += s->contactStats().contacts;
    }
    EXPECT_GT(evaluated, 20000u);
    // loads of the last step, and where the whole history of contacts has put the particles
    std::vector<std::pair<Vec3, Vec3>> out(2 * s->particles.size());
    const std::size_t n = s->particles.size();
    for (std::size_t i = 0; i < n; ++i) {
        const auto id = static_cast<std::size_t>(s->particles.id[i]);
        out[id] = {s->particles.force[i], s->particles.torque[i]};
        out[n + id] = {s->particles.x[i], s->particles.omega[i]};
    }
    return out;
}

} // namespace

class PairLoops : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(PairLoops, CompiledLoopMatchesGenericLoop) {
    const auto [hertz, energy] = GetParam();
    const auto a = run(hertz, false, energy);
    const auto b = run(hertz, true, energy);
    ASSERT_EQ(a.size(), b.size());
    // 1500 steps of a chaotic bed: the two loops may differ by round-off in the order of
    // operations (inlining lets the compiler fuse differently), and chaos amplifies it by
    // orders of magnitude over the run; identical physics keeps them within 1e-6 of the scale
    // four quantities in turn: force, torque (last step), position, spin (whole run)
    const char* what[] = {"force", "torque", "position", "angular velocity"};
    const std::size_t n = a.size() / 2;
    for (int q = 0; q < 4; ++q) {
        double scale = 0, diff = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& u = q < 2 ? a[i] : a[n + i];
            const auto& w = q < 2 ? b[i] : b[n + i];
            const Vec3& x = q % 2 == 0 ? u.first : u.second;
            const Vec3& y = q % 2 == 0 ? w.first : w.second;
            scale = std::max(scale, x.norm());
            diff = std::max(diff, (x - y).norm());
        }
        EXPECT_GT(scale, 0.0) << what[q];
        EXPECT_LE(diff, 1e-6 * scale) << what[q];
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, PairLoops, ::testing::Combine(::testing::Bool(), ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param) ? "hertz" : "linear") +
                                    (std::get<1>(info.param) ? "_energy" : "_noEnergy");
                         });
