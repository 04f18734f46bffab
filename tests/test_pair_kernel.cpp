// ctest-label: unit, 2 cores
// The pair loop compiled for a law (its evaluate inlined, sim/PairSweep.hpp) gives the same
// forces and torques as the generic loop that calls the law through the vtable; the batched
// sphere loop (sim/BatchedSphereSweep.hpp) gives the scalar loop's, and its generic, AVX2 and
// AVX-512 forms agree bit for bit.
#include "TestSupport.hpp"

#include "sim/BatchedSphereSweep.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>
#include <omp.h>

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

namespace {

/// A jammed lattice: 9^3 spheres 4 mm apart with radii 2 mm +- 2 %, so that about half the
/// neighbours overlap, with random velocities and spins, in a box; the law of makeLaw (rolling
/// friction on). Over a thousand contacts at once, rolling, sticking and sliding.
std::unique_ptr<Simulation> jammedLattice(bool energy, bool hertz, std::size_t rowsPerBlock = 512) {
    auto s = demtest::makeSim(2500.0, hertz ? 5e7 : 0.0);
    s->neighbourList().rowsPerBlock = rowsPerBlock;
    s->minParticlesPerThread = 1;
    s->setLaw(0, 0, makeLaw(hertz));
    s->setLaw(0, 1, makeLaw(hertz));
    const double a = 0.004;
    s->walls.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Zero(), Vec3::Constant(9 * a)));
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleId id = 0;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j)
            for (int k = 0; k < 9; ++k) {
                const Vec3 x = a * Vec3(i + 0.5, j + 0.5, k + 0.5);
                const double r = 0.5 * a * (1.0 + 0.02 * u(rng));
                const Vec3 v = 0.05 * Vec3(u(rng), u(rng), u(rng));
                const Vec3 w = 50.0 * Vec3(u(rng), u(rng), u(rng));
                s->particles.addSphere(id++, 0, r, 2500.0, x, v, w);
            }
    s->gravity = Vec3(0, 0, -9.81);
    s->dt = s->minCollisionTime(1.0) / 30;
    s->skin = 0.0004;
    s->trackEnergy = energy;
    s->initialise();
    return s;
}

/// Restores the automatic choice of the batched loop's form when a test ends.
struct IsaGuard {
    ~IsaGuard() { batchIsaOverride() = BatchIsa::automatic; }
};

} // namespace

// From one state, a step with the energy books off (the batched loop) gives the forces, torques
// and tangential springs of a step with them on (the scalar loop), to round-off.
class BatchedSphereLoop : public ::testing::TestWithParam<bool> {};

TEST_P(BatchedSphereLoop, OneStepMatchesScalarLoop) {
    const bool hertz = GetParam();
    auto a = jammedLattice(true, hertz), b = jammedLattice(true, hertz);
    for (int k = 0; k < 300; ++k) { // the same scalar steps: the same state, bit for bit
        a->step();
        b->step();
    }
    ASSERT_EQ(a->particles.x, b->particles.x);
    b->trackEnergy = false;
    std::size_t compared = 0;
    for (int k = 0; k < 2; ++k) { // the second step also reads the springs the first wrote
        a->step();
        b->step();
        ASSERT_GT(a->contactStats().contacts, 1000u);
        EXPECT_EQ(a->contactStats().contacts, b->contactStats().contacts);
        EXPECT_NEAR(a->contactStats().meanOverlap, b->contactStats().meanOverlap,
                    1e-12 * a->contactStats().meanOverlap);
        double fScale = 0, tScale = 0, fDiff = 0, tDiff = 0;
        for (std::size_t i = 0; i < a->particles.size(); ++i) {
            fScale = std::max(fScale, a->particles.force[i].norm());
            tScale = std::max(tScale, a->particles.torque[i].norm());
            fDiff = std::max(fDiff, (a->particles.force[i] - b->particles.force[i]).norm());
            tDiff = std::max(tDiff, (a->particles.torque[i] - b->particles.torque[i]).norm());
            ++compared;
        }
        EXPECT_LE(fDiff, 1e-12 * fScale) << "step " << k;
        EXPECT_LE(tDiff, 1e-12 * tScale) << "step " << k;
    }
    EXPECT_EQ(compared, 2 * a->particles.size());
}

// The generic (SSE2), AVX2 and AVX-512 forms of the batched loop round every operation alike:
// a run is the same to the last bit whichever the CPU takes.
TEST_P(BatchedSphereLoop, AllVectorFormsAgreeBitForBit) {
    const bool hertz = GetParam();
    std::vector<BatchIsa> forms{BatchIsa::generic};
#if defined(__x86_64__) && defined(__GNUC__)
    if (__builtin_cpu_supports("avx2")) forms.push_back(BatchIsa::avx2);
    if (widestBatchIsa() == BatchIsa::avx512) forms.push_back(BatchIsa::avx512);
#endif
    if (forms.size() < 2) GTEST_SKIP() << "this CPU runs only the generic form";
    IsaGuard guard;
    std::vector<std::unique_ptr<Simulation>> sims;
    for (std::size_t f = 0; f < forms.size(); ++f)
        sims.push_back(jammedLattice(false, hertz));
    std::size_t contacts = 0;
    for (int k = 0; k < 1000; ++k) {
        for (std::size_t f = 0; f < forms.size(); ++f) {
            batchIsaOverride() = forms[f];
            ASSERT_EQ(batchIsa(), forms[f]);
            sims[f]->step();
        }
        contacts += sims[0]->contactStats().contacts;
    }
    EXPECT_GT(contacts, 1000000u);
    // exact equality: one operation rounded differently would have grown to ~1e-6 by now
    for (std::size_t f = 1; f < forms.size(); ++f) {
        EXPECT_EQ(sims[0]->particles.x, sims[f]->particles.x) << "form " << f;
        EXPECT_EQ(sims[0]->particles.omega, sims[f]->particles.omega) << "form " << f;
        EXPECT_EQ(sims[0]->particles.force, sims[f]->particles.force) << "form " << f;
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, BatchedSphereLoop, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "hertz" : "linear"; });

// A sphere's orientation does not enter its dynamics: with `sphereOrientation` off the run is the
// same to the last bit, and the spheres keep the orientation they started with; on, each
// sphere's orientation has turned with its spin.
TEST(SphereOrientation, OffLeavesTheDynamicsAndKeepsTheStartOrientation) {
    auto on = jammedLattice(false, false), off = jammedLattice(false, false);
    off->sphereOrientation = false;
    for (int k = 0; k < 500; ++k) {
        on->step();
        off->step();
    }
    EXPECT_EQ(on->particles.x, off->particles.x);
    EXPECT_EQ(on->particles.omega, off->particles.omega);
    std::size_t turned = 0;
    for (std::size_t i = 0; i < on->particles.size(); ++i) {
        EXPECT_EQ(off->particles.q[i].coeffs(), Quat::Identity().coeffs());
        turned += on->particles.q[i].angularDistance(Quat::Identity()) > 1e-3;
    }
    EXPECT_GT(turned, on->particles.size() / 2); // started with spins of tens of rad/s
}

// The pair loop's loads are summed block by block into windows, and the windows into the
// particles in block order, whichever thread ran a block: a dense, spinning lattice (thousands of
// contacts, each particle's loads from several blocks) runs the same to the last bit on 1, 2 and
// 3 threads, with the batched loop (blocks handed out as threads come free) and with the scalar
// loop of runs with energy books.
class ThreadCount : public ::testing::TestWithParam<bool> {};

TEST_P(ThreadCount, JammedLatticeRunsTheSameToTheLastBit) {
    const bool energy = GetParam();
    const int before = omp_get_max_threads();
    std::vector<std::unique_ptr<Simulation>> sims;
    for (const int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        sims.push_back(jammedLattice(energy, false, 32));
        for (int k = 0; k < 400; ++k)
            sims.back()->step();
    }
    omp_set_num_threads(before);
    ASSERT_GT(sims[0]->contactStats().contacts, 1000u);
    ASSERT_GE(sims[0]->neighbourList().rowBlocks().size(), 4u);
    for (std::size_t t = 1; t < sims.size(); ++t) {
        EXPECT_EQ(sims[0]->particles.x, sims[t]->particles.x) << t + 1 << " threads";
        EXPECT_EQ(sims[0]->particles.omega, sims[t]->particles.omega) << t + 1 << " threads";
        EXPECT_EQ(sims[0]->particles.force, sims[t]->particles.force) << t + 1 << " threads";
    }
}

INSTANTIATE_TEST_SUITE_P(Loops, ThreadCount, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "scalar" : "batched"; });

// The near list (NeighbourList::refreshNear) changes which pairs the batched loop tests, never
// which touch: 3000 steps of the agitated jammed lattice with it, and with the whole list, end
// in the same positions, spins and springs to the last bit, on one thread and on two. The near
// skin is small here (a tenth of the skin) so that it is drawn again many times.
TEST(NearList, TheBatchedLoopGivesTheWholeListsNumbers) {
    const int before = omp_get_max_threads();
    for (const int threads : {1, 2}) {
        omp_set_num_threads(threads); // the lattice's initialise takes the threads
        auto whole = jammedLattice(false, false, 32), near = jammedLattice(false, false, 32);
        whole->nearSkinFraction = 0.0;
        near->nearSkinFraction = 0.1;
        const std::size_t wholeDraws = whole->neighbourList().nearDraws(); // initialise's
        for (int k = 0; k < 3000; ++k) {
            whole->step();
            near->step();
        }
        ASSERT_GT(whole->contactStats().contacts, 500u);
        EXPECT_EQ(whole->contactStats().contacts, near->contactStats().contacts);
        EXPECT_TRUE(whole->particles.x == near->particles.x) << threads << " threads";
        EXPECT_TRUE(whole->particles.omega == near->particles.omega) << threads << " threads";
        const auto& hw = whole->neighbourList().history();
        const auto& hn = near->neighbourList().history();
        ASSERT_EQ(hw.size(), hn.size());
        std::size_t springs = 0;
        for (std::size_t k = 0; k < hw.size(); ++k) {
            EXPECT_TRUE(hw[k].tangentialSpring == hn[k].tangentialSpring) << "slot " << k;
            springs += hw[k].tangentialSpring != Vec3::Zero();
        }
        EXPECT_GT(springs, 200u);
        // drawn many times, and holding fewer pairs than the whole list
        const NeighbourList& nl = near->neighbourList();
        EXPECT_GT(nl.nearDraws(), nl.builds() + 20) << "builds " << nl.builds();
        EXPECT_EQ(whole->neighbourList().nearDraws(), wholeDraws);
        EXPECT_LT(nl.nearSlots().size(), nl.nPairs());
        std::printf("%d threads: %zu builds, %zu near draws, %zu of %zu pairs near\n", threads,
                    nl.builds(), nl.nearDraws(), nl.nearSlots().size(), nl.nPairs());
    }
    omp_set_num_threads(before);
}
