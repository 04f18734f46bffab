#include "contact/Restitution.hpp"

#include "core/Types.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace dem {

LinearCollision clampedLinearCollision(double zeta) {
    // Overlap x(t) of x'' + 2 b x' + w0^2 x = 0, x(0) = 0, x'(0) = 1 (w0 = 1, b = zeta); the
    // contact ends when the force w0^2 x + 2 b x' first vanishes, before x does.
    if (zeta <= 0.0) return {1.0, kPi};
    const double b = zeta;
    if (zeta < 1.0 - 1e-9) {
        // under-damped: x = exp(-b t) sin(w t) / w; force ~ (w^2 - b^2)/w sin + 2 b cos
        const double w = std::sqrt(1.0 - b * b);
        const double phase = kPi - std::atan2(2.0 * b * w, w * w - b * b);
        const double t = phase / w;
        const double vEnd = std::exp(-b * t) * (std::cos(phase) - b / w * std::sin(phase));
        return {-vEnd, t};
    }
    // critically and over-damped: x = (exp(r1 t) - exp(r2 t)) / (2 s), r = -b +- s; clamped
    // e keeps falling below exp(-2) as damping grows (Schwager & Poeschel 2007)
    const double s = std::sqrt(std::max(b * b - 1.0, 1e-18));
    const double r1 = -b + s, r2 = -b - s;
    const double t = std::log((1.0 + 2.0 * b * r2) / (1.0 + 2.0 * b * r1)) / (2.0 * s);
    const double vEnd = (r1 * std::exp(r1 * t) - r2 * std::exp(r2 * t)) / (2.0 * s);
    return {-vEnd, t};
}

namespace {
template <class F> double bisect(F f, double target, double lo, double hi) {
    // f decreasing in its argument
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (f(mid) > target)
            lo = mid;
        else
            hi = mid;
        if (hi - lo < 1e-13 * (1.0 + hi)) break;
    }
    return 0.5 * (lo + hi);
}

// The root of f = target for f decreasing on [lo, hi], by regula falsi with the Illinois
// halving: superlinear, so about a fifth of bisection's evaluations where each is an ODE
// integration. Still bracketed: it cannot leave [lo, hi].
template <class F> double illinois(F f, double target, double lo, double hi) {
    double flo = f(lo) - target, fhi = f(hi) - target;
    if (!(flo > 0)) return lo;
    if (!(fhi < 0)) return hi;
    int kept = 0; // which end stayed last time: +1 lo, -1 hi
    double x = lo;
    for (int it = 0; it < 200; ++it) {
        const double previous = x;
        x = hi - fhi * (hi - lo) / (fhi - flo);
        const double fx = f(x) - target;
        if (fx == 0) return x;
        if (fx > 0) {
            lo = x, flo = fx;
            if (kept == -1) fhi *= 0.5;
            kept = -1;
        } else {
            hi = x, fhi = fx;
            if (kept == 1) flo *= 0.5;
            kept = 1;
        }
        if (std::abs(x - previous) < 1e-13 * (1.0 + std::abs(x)) || hi - lo < 1e-13 * (1.0 + hi))
            break;
    }
    return x;
}
} // namespace

double linearDampingRatio(double e) {
    if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
    if (e == 1.0) return 0.0;
    return bisect([](double z) { return clampedLinearCollision(z).restitution; }, e, 0.0, 1e3);
}

double linearDampingRatioUnclamped(double e) {
    if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
    const double l = std::log(e);
    return -l / std::sqrt(kPi * kPi + l * l);
}

HertzCollision dimensionlessHertzCollision(double alpha) {
    // RK4 on (s, u = s'); the step is small against the dimensionless duration (~3.2).
    const double h = 1e-4;
    double s = 0.0, u = 1.0, t = 0.0;
    double sMax = 0.0, fMax = 0.0;
    auto acc = [alpha](double s_, double u_) {
        const double sp = s_ > 0.0 ? s_ : 0.0;
        // s^1.5 and s^0.25 by square roots: a few times cheaper than pow
        const double root = std::sqrt(sp);
        const double f = sp * root + alpha * std::sqrt(root) * u_;
        return f > 0.0 ? -f : 0.0;
    };
    for (int it = 0; it < 10000000; ++it) {
        const double k1s = u, k1u = acc(s, u);
        const double k2s = u + 0.5 * h * k1u, k2u = acc(s + 0.5 * h * k1s, u + 0.5 * h * k1u);
        const double k3s = u + 0.5 * h * k2u, k3u = acc(s + 0.5 * h * k2s, u + 0.5 * h * k2u);
        const double k4s = u + h * k3u, k4u = acc(s + h * k3s, u + h * k3u);
        const double sn = s + h / 6.0 * (k1s + 2 * k2s + 2 * k3s + k4s);
        const double un = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
        t += h;
        s = sn;
        u = un;
        sMax = std::max(sMax, s);
        fMax = std::max(fMax, -acc(s, u));
        if (t > 1e-3 && (s <= 0.0 || acc(s, u) >= 0.0)) break;
    }
    return {-u, t, sMax, fMax};
}

double hertzDampingAlpha(double e) {
    if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must be in (0, 1]");
    if (e == 1.0) return 0.0;
    // each integration costs about a millisecond: cache per requested restitution
    static std::mutex m;
    static std::map<double, double> cache;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(e);
    if (it != cache.end()) return it->second;
    const double a = illinois([](double al) { return dimensionlessHertzCollision(al).restitution; },
                              e, 0.0, 20.0);
    cache[e] = a;
    return a;
}

} // namespace dem
