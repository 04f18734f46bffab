// Micro-benchmarks of the hot kernels: one sphere contact evaluation, a full time step of a dense
// bed (neighbour upkeep + contacts + integration) with and without energy books and contact
// observers, and integration alone.
// Run: build/bench/bench_kernels
#include "laws/LinearSpringDashpot.hpp"
#include "sim/Simulation.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <benchmark/benchmark.h>

#include <random>

using namespace dem;

namespace {

std::unique_ptr<Simulation> denseBed(std::size_t nSide, double overlapFrac, bool contacts) {
    auto s = std::make_unique<Simulation>();
    s->materials = {{"grain", 2500, 0, 0.25}, {"wall", 0, 0, 0.25}};
    s->lawIndex.assign(4, -1);
    LinearSpringDashpotParams p;
    p.kn = 1e5;
    p.common.restitution = 0.5;
    p.common.friction = 0.5;
    s->setLaw(0, 0, std::make_unique<LinearSpringDashpot>(p));
    s->setLaw(0, 1, std::make_unique<LinearSpringDashpot>(p));
    // a simple-cubic lattice squeezed by overlapFrac into a box that fits it: it stays put, so
    // every particle keeps its six contacts (three per particle in the half list)
    const double d = 0.004, a = d * (1.0 - (contacts ? overlapFrac : -0.5));
    std::mt19937_64 rng(1);
    std::normal_distribution<double> nd(0, contacts ? 1e-4 : 0.05);
    ParticleId id = 0;
    for (std::size_t k = 0; k < nSide; ++k)
        for (std::size_t j = 0; j < nSide; ++j)
            for (std::size_t i = 0; i < nSide; ++i)
                s->particles.addSphere(id++, 0, 0.5 * d, 2500, Vec3(i * a, j * a, k * a),
                                       Vec3(nd(rng), nd(rng), nd(rng)));
    s->gravity = Vec3(0, 0, -9.81);
    if (contacts) {
        const double L = (static_cast<double>(nSide) - 1) * a + d;
        s->walls.push_back(std::make_unique<BoxWall>("box", 1, Vec3::Constant(-0.5 * d),
                                                     Vec3::Constant(L - 0.5 * d)));
    }
    s->dt = s->minCollisionTime(1) / 20;
    s->skin = 0.25 * d;
    return s;
}

void BM_SphereContactLinear(benchmark::State& state) {
    LinearSpringDashpotParams p;
    p.kn = 1e5;
    p.common.restitution = 0.5;
    p.common.friction = 0.5;
    const LinearSpringDashpot law(p);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<ContactGeometry> geo(1024);
    for (auto& g : geo) {
        g.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
        g.overlap = 1e-6 * (1.5 + u(rng));
        g.vRel = Vec3(u(rng), u(rng), u(rng));
        g.omegaRel = Vec3::Zero();
        g.effRadius = 0.001;
        g.effMass = 1e-5;
    }
    std::vector<ContactHistory> hist(geo.size());
    std::size_t k = 0;
    for (auto _ : state) {
        const ContactForce f = law.evaluate(geo[k], hist[k], 1e-6);
        benchmark::DoNotOptimize(f.force);
        k = (k + 1) & 1023;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereContactLinear);

void BM_DenseBedStep(benchmark::State& state) {
    auto s = denseBed(static_cast<std::size_t>(state.range(0)), 0.001, true);
    s->trackEnergy = state.range(1) != 0;
    s->initialise();
    for (int k = 0; k < 20; ++k)
        s->step();
    for (auto _ : state)
        s->step();
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s->particles.size()));
    state.counters["contacts_per_particle"] =
        static_cast<double>(s->contactStats().contacts) / static_cast<double>(s->particles.size());
}
// args: lattice side (N = side^3), energy bookkeeping on/off
BENCHMARK(BM_DenseBedStep)
    ->Args({20, 1})
    ->Args({40, 1})
    ->Args({40, 0})
    ->Unit(benchmark::kMillisecond);

void BM_IntegrationOnly(benchmark::State& state) {
    auto s = denseBed(static_cast<std::size_t>(state.range(0)), 0.0, false);
    // a sparse gas: no contacts, rebuilds only every few thousand steps
    s->initialise();
    for (auto _ : state)
        s->step();
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s->particles.size()));
}
/// Watches every contact and does nothing with it: what observing alone costs.
struct IdleObserver final : ContactObserver {
    std::size_t seen = 0;
    void contacts(const Simulation&, const std::vector<ContactEvent>& e) override {
        seen += e.size();
    }
};

void BM_DenseBedStepObserved(benchmark::State& state) {
    // the dense bed without energy books, with 0 or 1 idle observers of every contact: with none
    // the step is the one BM_DenseBedStep/40/0 times (no records, no events)
    auto s = denseBed(static_cast<std::size_t>(state.range(0)), 0.001, true);
    s->trackEnergy = false;
    IdleObserver idle;
    if (state.range(1) != 0) s->addObserver(&idle);
    s->initialise();
    for (int k = 0; k < 20; ++k)
        s->step();
    for (auto _ : state)
        s->step();
    benchmark::DoNotOptimize(idle.seen);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s->particles.size()));
}
// args: lattice side, observers
BENCHMARK(BM_DenseBedStepObserved)->Args({40, 0})->Args({40, 1})->Unit(benchmark::kMillisecond);

BENCHMARK(BM_IntegrationOnly)->Arg(32)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
