// Reference solutions for the convex narrow phase: random shapes and poses, a brute-force
// support function from the surface parametrisation, and a brute-force global minimisation of the
// penetration function over all directions. Shared by the unit and validation tests.
#pragma once

#include "contact/ShapeContact.hpp"
#include "shapes/SupportFunction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace dem::reference {

inline Mat3 randomRotation(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Quat q(n(rng), n(rng), n(rng), n(rng));
    q.normalize();
    return q.toRotationMatrix();
}

inline Vec3 randomUnit(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Vec3(n(rng), n(rng), n(rng)).normalized();
}

/// Random shapes of the kinds the issue names: ellipsoids, blocky (m up to 10), cylinder-like;
/// aspect ratios b/a, c/a from 0.3 to 1.
inline Superquadric randomShape(std::mt19937_64& rng, double size) {
    std::uniform_real_distribution<double> aspect(0.3, 1.0), expo(2.0, 10.0), pick(0.0, 1.0);
    const double a = size, b = size * aspect(rng), c = size * aspect(rng);
    const double kind = pick(rng);
    if (kind < 0.3) return Superquadric::uniform(a, b, c, 2.0);
    if (kind < 0.8) return Superquadric::uniform(a, b, c, expo(rng));
    return {Vec3(a, b, c), expo(rng), 2.0};
}

/// max of x.d over the surface by a parameter grid refined around the best point: uses only
/// surfacePoint(), none of the closed-form support code.
inline double bruteSupport(const Superquadric& s, const Vec3& d) {
    double best = -HUGE_VAL, be = 0, bo = 0;
    double lo1 = -0.5 * kPi, hi1 = 0.5 * kPi, lo2 = -kPi, hi2 = kPi;
    const int n = 60;
    for (int zoom = 0; zoom < 12; ++zoom) {
        for (int a = 0; a <= n; ++a)
            for (int b = 0; b <= n; ++b) {
                const double eta = lo1 + (hi1 - lo1) * a / n, om = lo2 + (hi2 - lo2) * b / n;
                const double v = s.surfacePoint(eta, om).dot(d);
                if (v > best) best = v, be = eta, bo = om;
            }
        const double w1 = 3.0 * (hi1 - lo1) / n, w2 = 3.0 * (hi2 - lo2) / n;
        lo1 = std::max(-0.5 * kPi, be - w1), hi1 = std::min(0.5 * kPi, be + w1);
        lo2 = bo - w2, hi2 = bo + w2;
    }
    return best;
}

/// g(u) = h_i(u) + h_j(-u) - d.u, with h from the support point alone (Superquadric::support,
/// whose closed form the first test checks against the surface).
struct PairFunction {
    const ContactBody& i;
    const ContactBody& j;
    double operator()(const Vec3& u) const {
        auto h = [](const ContactBody& b, const Vec3& dir) {
            if (!b.shape) return b.radius;
            const Vec3 d = b.rotation.transpose() * dir;
            return b.shape->support(d).dot(d);
        };
        return h(i, u) + h(j, -u) - (j.x - i.x).dot(u);
    }
};

/// Global minimum of g over the unit sphere: 3000 Fibonacci directions, then Nelder-Mead in
/// tangent coordinates from the six best (no derivatives, no warm start).
inline std::pair<double, Vec3> bruteMinimum(const PairFunction& g) {
    const int n = 3000;
    std::vector<std::pair<double, Vec3>> samples;
    samples.reserve(n);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
        const double z = 1.0 - (k + 0.5) * 2.0 / n, r = std::sqrt(1.0 - z * z);
        const Vec3 u(r * std::cos(golden * k), r * std::sin(golden * k), z);
        samples.push_back({g(u), u});
    }
    std::partial_sort(samples.begin(), samples.begin() + 6, samples.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::pair<double, Vec3> best = samples[0];
    for (int s = 0; s < 6; ++s) {
        const Vec3 u0 = samples[s].second;
        const Vec3 a = std::abs(u0.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 t1 = (a - a.dot(u0) * u0).normalized(), t2 = u0.cross(t1);
        auto f = [&](double x, double y) { return g((u0 + x * t1 + y * t2).normalized()); };
        double P[3][2] = {{0, 0}, {0.03, 0}, {0, 0.03}};
        double F[3];
        for (int k = 0; k < 3; ++k)
            F[k] = f(P[k][0], P[k][1]);
        for (int it = 0; it < 2000; ++it) {
            int order[3] = {0, 1, 2};
            std::sort(order, order + 3, [&](int x, int y) { return F[x] < F[y]; });
            const int lo = order[0], mid = order[1], hi = order[2];
            const double cx = 0.5 * (P[lo][0] + P[mid][0]), cy = 0.5 * (P[lo][1] + P[mid][1]);
            const double rx = 2 * cx - P[hi][0], ry = 2 * cy - P[hi][1], fr = f(rx, ry);
            if (fr < F[lo]) {
                const double ex = 3 * cx - 2 * P[hi][0], ey = 3 * cy - 2 * P[hi][1];
                const double fe = f(ex, ey);
                if (fe < fr)
                    P[hi][0] = ex, P[hi][1] = ey, F[hi] = fe;
                else
                    P[hi][0] = rx, P[hi][1] = ry, F[hi] = fr;
            } else if (fr < F[mid]) {
                P[hi][0] = rx, P[hi][1] = ry, F[hi] = fr;
            } else {
                const double kx = 0.5 * (cx + P[hi][0]), ky = 0.5 * (cy + P[hi][1]);
                const double fk = f(kx, ky);
                if (fk < F[hi]) {
                    P[hi][0] = kx, P[hi][1] = ky, F[hi] = fk;
                } else { // shrink towards the best
                    for (int q : {mid, hi}) {
                        P[q][0] = 0.5 * (P[q][0] + P[lo][0]), P[q][1] = 0.5 * (P[q][1] + P[lo][1]);
                        F[q] = f(P[q][0], P[q][1]);
                    }
                }
            }
            if (std::abs(P[hi][0] - P[lo][0]) + std::abs(P[hi][1] - P[lo][1]) < 1e-13) break;
        }
        const int lo = int(std::min_element(F, F + 3) - F);
        if (F[lo] < best.first) best = {F[lo], (u0 + P[lo][0] * t1 + P[lo][1] * t2).normalized()};
    }
    return best;
}

/// How the narrow phase did on a batch of random pairs, against bruteMinimum.
struct PairBatch {
    int pairs = 0, touching = 0, fellBack = 0, unresolved = 0, wrongSide = 0;
    double worstOverlap = 0.0; ///< |overlap - brute| / smaller size, touching pairs
    double worstNormal = 0.0;  ///< |g(normal) - brute| / smaller size: the normal's effect on g
    double meanEvaluations = 0.0;
};

/// nPairs random pairs (sizes `size` and `size` x [minRatio, 1]) placed along a random line so
/// that their overlap along it is -1 % .. +15 % of the smaller size (the true overlap is less,
/// so some do not touch).
inline PairBatch compareRandomPairs(int nPairs, unsigned seed, double size, double minRatio) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> ratio(minRatio, 1.0), frac(-0.01, 0.15);
    PairBatch r;
    r.pairs = nPairs;
    long evaluations = 0;
    for (int k = 0; k < nPairs; ++k) {
        const double small = size * ratio(rng);
        const Superquadric si = randomShape(rng, size);
        const Superquadric sj = randomShape(rng, small);
        ContactBody a{Vec3::Zero(), randomRotation(rng), &si, shapeProperties(si).boundingRadius};
        ContactBody b{Vec3::Zero(), randomRotation(rng), &sj, shapeProperties(sj).boundingRadius};
        const Vec3 line = randomUnit(rng);
        const double reach = superquadricSupport(si, a.rotation.transpose() * line).h +
                             superquadricSupport(sj, -(b.rotation.transpose() * line)).h;
        b.x = (reach - frac(rng) * small) * line;

        const ShapeContact c = shapeContact(a, b, Vec3::Zero());
        evaluations += c.iterations;
        const auto brute = bruteMinimum(PairFunction{a, b});
        r.fellBack += c.fellBack;
        r.unresolved += c.unresolved;
        if (c.touching != (brute.first > 0.0)) {
            // only a pair at the touching threshold (within the tolerance) may disagree
            if (std::abs(brute.first) > 1e-9 * small) ++r.wrongSide;
            continue;
        }
        if (!c.touching) continue;
        ++r.touching;
        r.worstOverlap = std::max(r.worstOverlap, std::abs(c.overlap - brute.first) / small);
        // on near-flat faces g hardly depends on the direction, so the normal is judged by what
        // it does to g: g at our normal must equal the brute-force minimum
        const double gAtNormal = PairFunction{a, b}(-c.normal);
        r.worstNormal = std::max(r.worstNormal, std::abs(gAtNormal - brute.first) / small);
    }
    r.meanEvaluations = double(evaluations) / nPairs;
    std::printf(
        "touching %d of %d, fell back %d, unresolved %d, wrong side %d, worst overlap "
        "error %.2e, worst g at normal %.2e (of the smaller size), %.1f evaluations per pair\n",
        r.touching, nPairs, r.fellBack, r.unresolved, r.wrongSide, r.worstOverlap, r.worstNormal,
        r.meanEvaluations);
    return r;
}

/// What every batch must show: a quarter of the pairs or more touching, touching decided as
/// the brute force does, none unresolved, overlap and g at the normal within 1e-6 of the smaller
/// size.
inline void expectAgreement(const PairBatch& r) {
    EXPECT_GT(r.touching, r.pairs / 4);
    EXPECT_EQ(r.wrongSide, 0);
    EXPECT_EQ(r.unresolved, 0);
    EXPECT_LT(r.worstOverlap, 1e-6);
    EXPECT_LT(r.worstNormal, 1e-6);
}

} // namespace dem::reference
