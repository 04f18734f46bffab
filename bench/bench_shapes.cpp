// Micro-benchmarks of the convex narrow phase (contact/ShapeContact.hpp): one pair contact,
// from a cold start (the centre line: a new contact) and warm-started from the last normal after
// a small turn of both bodies (a contact that persists, the common case in a bed), for spheres,
// ellipsoids and blocky shapes. Compare with BM_SphereContactLinear and the sphere bed's cost per
// contact in bench_kernels. Run: build/bench/bench_shapes
#include "contact/ShapeContact.hpp"
#include "shapes/SupportFunction.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

using namespace dem;

namespace {

struct PairCase {
    Superquadric a, b;
    ContactBody bi, bj;
    Vec3 hint; ///< converged direction of the previous step
    Mat3 turn; ///< rotation applied to both per step (about 1e-3 rad)
};

Superquadric shapeOf(int kind, double size) {
    switch (kind) {
    case 0:
        return Superquadric::uniform(size, size, size, 2.0); // sphere-shaped
    case 1:
        return Superquadric::uniform(size, 0.7 * size, 0.5 * size, 2.0); // ellipsoid 2:1
    case 2:
        return Superquadric::uniform(size, 0.7 * size, 0.5 * size, 4.0); // m = 4, 2:1
    case 3:
        return Superquadric::uniform(size, 0.8 * size, 0.6 * size, 8.0); // m = 8
    default:
        return {Vec3(0.6 * size, 0.6 * size, size), 8.0, 2.0}; // cylinder-like
    }
}

/// 256 touching pairs of the kind in random orientations, overlap ~0.5 % of the size.
std::vector<PairCase> makePairs(int kind) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<PairCase> pairs;
    const double size = 0.002;
    while (pairs.size() < 256) {
        PairCase c{shapeOf(kind, size), shapeOf(kind, size), {}, {},
                   Vec3::Zero(),        Mat3::Identity()};
        auto rot = [&] {
            return Quat(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
        };
        c.bi = {Vec3::Zero(), rot(), nullptr, shapeProperties(c.a).boundingRadius};
        c.bj = {Vec3::Zero(), rot(), nullptr, shapeProperties(c.b).boundingRadius};
        const Vec3 line = Vec3(n(rng), n(rng), n(rng)).normalized();
        const double reach = superquadricSupport(c.a, c.bi.rotation.transpose() * line).h +
                             superquadricSupport(c.b, -(c.bj.rotation.transpose() * line)).h;
        c.bj.x = (reach - 0.005 * size) * line;
        c.turn =
            Eigen::AngleAxisd(1e-3, Vec3(n(rng), n(rng), n(rng)).normalized()).toRotationMatrix();
        pairs.push_back(c);
    }
    return pairs;
}

void bindShapes(std::vector<PairCase>& pairs) {
    for (PairCase& c : pairs)
        c.bi.shape = &c.a, c.bj.shape = &c.b;
}

void BM_NarrowPhaseCold(benchmark::State& state) {
    std::vector<PairCase> pairs = makePairs(static_cast<int>(state.range(0)));
    bindShapes(pairs);
    std::size_t k = 0, evals = 0, calls = 0;
    for (auto _ : state) {
        const ShapeContact c = shapeContact(pairs[k].bi, pairs[k].bj, Vec3::Zero());
        benchmark::DoNotOptimize(c.overlap);
        evals += static_cast<std::size_t>(c.iterations), ++calls;
        k = (k + 1) & 255;
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["evaluations"] = double(evals) / double(calls);
}

void BM_NarrowPhaseWarm(benchmark::State& state) {
    std::vector<PairCase> pairs = makePairs(static_cast<int>(state.range(0)));
    bindShapes(pairs);
    for (PairCase& c : pairs)
        c.hint = -shapeContact(c.bi, c.bj, Vec3::Zero()).normal;
    std::size_t k = 0, evals = 0, calls = 0;
    for (auto _ : state) {
        PairCase& c = pairs[k];
        // both bodies turn a little, as in one time step, then the contact is found again from
        // the last normal
        c.bi.rotation = c.turn * c.bi.rotation;
        c.bj.rotation = c.turn.transpose() * c.bj.rotation;
        const ShapeContact r = shapeContact(c.bi, c.bj, c.hint);
        c.hint = -r.normal;
        benchmark::DoNotOptimize(r.overlap);
        evals += static_cast<std::size_t>(r.iterations), ++calls;
        k = (k + 1) & 255;
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["evaluations"] = double(evals) / double(calls);
}

void BM_SupportFunction(benchmark::State& state) {
    const Superquadric s = shapeOf(static_cast<int>(state.range(0)), 0.002);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<Vec3> dirs(256);
    for (Vec3& d : dirs)
        d = Vec3(n(rng), n(rng), n(rng)).normalized();
    std::size_t k = 0;
    for (auto _ : state) {
        const SupportValue v = superquadricSupport(s, dirs[k]);
        benchmark::DoNotOptimize(v.h);
        benchmark::DoNotOptimize(v.hessian);
        k = (k + 1) & 255;
    }
    state.SetItemsProcessed(state.iterations());
}

// arg: 0 sphere-shaped, 1 ellipsoid 2:1, 2 m = 4 2:1, 3 m = 8, 4 cylinder-like (n1 8, n2 2)
BENCHMARK(BM_SupportFunction)->DenseRange(0, 4);
BENCHMARK(BM_NarrowPhaseCold)->DenseRange(0, 4);
BENCHMARK(BM_NarrowPhaseWarm)->DenseRange(0, 4);

} // namespace

BENCHMARK_MAIN();
