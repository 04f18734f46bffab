// exp2 and log2 written for loops the compiler vectorises.
//
// The library's exp2 and log2 are calls, which no loop vectorises, and their table lookups
// would need gathers. These are branch-free polynomials on the bits of the argument (range
// reduction by the exponent field, then a short polynomial), so a loop over an array of arguments
// compiles to vector instructions in any width. Built with -ffp-contract=off they round every
// operation alike in any vector width, so a lane gives the same bits as the scalar call: a run
// does not depend on which form a loop took (sim/BatchedSphereSweep.hpp has the same rule).
//
// Accuracy: within 3 ulp of the exact result over the ranges given (tests/test_vector_lanes.cpp
// checks them against long double), enough for the superquadric support function, whose
// powers feed a Newton iteration converged to 1e-12 of the size.
#pragma once

#include "core/Types.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace dem {

namespace vmath {

DEM_ALWAYS_INLINE std::uint64_t bitsOf(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

DEM_ALWAYS_INLINE double fromBits(std::uint64_t u) {
    double x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

} // namespace vmath

/// log2(x) for normal x > 0 (no checks: zero, negative, subnormal, infinite or NaN arguments
/// give meaningless finite numbers; callers select those lanes away).
DEM_ALWAYS_INLINE double log2Lanes(double x) {
    using namespace vmath;
    const std::uint64_t u = bitsOf(x);
    // x = 2^e m with m in [sqrt(1/2), sqrt(2)): the mantissa as a number in [1, 2), halved
    // where above sqrt(2) (compared as doubles: SSE2 and AVX2 have no unsigned 64-bit compare)
    const double m1 = fromBits((u & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
    const bool upper = m1 > 1.4142135623730950488;
    const double m = upper ? 0.5 * m1 : m1;
    // the exponent as a double without an integer conversion (none is vectorised before
    // AVX-512): its 11 bits placed in the mantissa of 2^52, then 2^52 + 1023 taken away
    const double e = fromBits(((u >> 52) & 0x7ff) | 0x4330000000000000ULL) -
                     (4503599627370496.0 + 1023.0) + (upper ? 1.0 : 0.0);
    // log(m) = 2 atanh(s) = 2 s + 2 s^3 R(s^2), s = (m - 1) / (m + 1), |s| <= 0.1716; R a
    // Chebyshev fit of degree 6 on [0, 0.02944] (the series 1/3 + z/5 + ... economised),
    // within 5e-18 of log(m) relative
    const double f = m - 1.0;
    const double s = f / (2.0 + f);
    const double s2 = s * s;
    double r = 0.07308224842521703;
    r = r * s2 + 0.07665860800278021;
    r = r * s2 + 0.09091444562630861;
    r = r * s2 + 0.1111110556739754;
    r = r * s2 + 0.14285714312987743;
    r = r * s2 + 0.19999999999949752;
    r = r * s2 + 0.3333333333333335;
    // 2 s + 2 s^3 r: the leading term kept apart, where the rounding matters most
    constexpr double kInvLn2 = 1.4426950408889634074;
    return e + (2.0 * s + 2.0 * s * s2 * r) * kInvLn2;
}

/// 2^y for any y; below -1022 it gives 2^-1022 times 2^(y - round(y)) (a tiny normal number, not
/// zero), above 1023 2^1023 times the same.
DEM_ALWAYS_INLINE double exp2Lanes(double y) {
    using namespace vmath;
    y = std::min(std::max(y, -1022.0), 1023.0);
    // n = round(y) as the low bits of y + 1.5 2^52, r = y - n in [-1/2, 1/2]
    constexpr double kShift = 6755399441055744.0;
    const double t = y + kShift;
    const double r = y - (t - kShift);
    // e^a = 1 + a + a^2 P(a), a = r ln 2 in [-0.347, 0.347]; P a Chebyshev fit of degree 9
    // (the Taylor series 1/2 + a/6 + ... economised), within 2e-17 of e^a relative
    constexpr double kLn2 = 0.69314718055994530942;
    const double a = r * kLn2;
    double p = 2.5100375832561234e-08;
    p = p * a + 2.7620075879983367e-07;
    p = p * a + 2.7557268480310024e-06;
    p = p * a + 2.4801521322368692e-05;
    p = p * a + 0.00019841269863040545;
    p = p * a + 0.0013888888917196719;
    p = p * a + 0.008333333333330065;
    p = p * a + 0.041666666666624164;
    p = p * a + 0.16666666666666669;
    p = p * a + 0.5000000000000001;
    p = p * a * a + a; // e^a - 1, its leading term kept apart
    // 2^n from the exponent field: the low 11 bits of n + 1023 (n in [-1022, 1023])
    const double scale = fromBits((bitsOf(t) + 1023) << 52);
    return (1.0 + p) * scale;
}

} // namespace dem
