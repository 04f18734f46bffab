// Mixing indices of a two-component mixture sampled in cells (Lacey 1954; Danckwerts 1952).
// Each cell c holds n_c particles, of which a fraction x_c is the tracer; over the N sampled
// particles the tracer's fraction is p. With the number-weighted variance of the cells'
// fractions  s^2 = sum_c n_c (x_c - p)^2 / N,  the variance of a fully segregated mixture
// s0^2 = p (1 - p) and that of a random one  sr^2 = p (1 - p) / nbar  (nbar = N / cells):
//   Lacey index  M = (s0^2 - s^2) / (s0^2 - sr^2)   (0 segregated, 1 randomly mixed)
//   intensity of segregation  I = s^2 / s0^2         (1 segregated, ~0 mixed)
// Cells with fewer than a minimum count are left out (their fractions are noise).
#pragma once

#include <cstddef>
#include <vector>

namespace dem {

struct MixingIndex {
    std::size_t cells = 0;   ///< cells sampled (with enough particles)
    double particles = 0.0;  ///< N, in those cells
    double fraction = 0.0;   ///< p
    double variance = 0.0;   ///< s^2
    double segregated = 0.0; ///< s0^2
    double random = 0.0;     ///< sr^2
    double lacey = 0.0;      ///< M
    double intensity = 0.0;  ///< I
};

/// From each cell's count and tracer count (equal-length lists).
MixingIndex mixingIndex(const std::vector<double>& count, const std::vector<double>& tracer,
                        double minCount);

/// Fits M(t) = 1 - (1 - M0) exp(-k t) by least squares on log(1 - M) over the points with
/// M < mMax (before the plateau, where 1 - M is noise): the mixing rate k (1/s), M0, and the
/// points used (k = 0 with fewer than two).
struct MixingRate {
    double rate = 0.0, m0 = 0.0;
    std::size_t points = 0;
};
MixingRate fitMixingRate(const std::vector<double>& t, const std::vector<double>& m,
                         double mMax = 0.9);

} // namespace dem
