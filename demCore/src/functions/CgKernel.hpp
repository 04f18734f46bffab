// The coarse-graining kernels of `coarseGraining` (Weinhart, Thornton, Luding & Bokhove 2012,
// Granular Matter 14:289; MercuryDPM's MercuryCG): smooth weights phi(r) with integral one over
// space that turn particle quantities into continuum fields, rho(r) = sum_i m_i phi(r - r_i).
//   gaussian  phi = exp(-r^2 / (2 w^2)) / N, cut off at r = 3w, N its integral over the ball
//             (w: the standard deviation, MercuryCG's width)
//   lucy      phi = 105 / (16 pi c^3) (1 - r/c)^3 (1 + 3 r/c) for r < c (c: the cutoff); it
//             smooths like a Gaussian of w = c / sqrt(12) (the same variance along an axis)
#pragma once

#include "core/Types.hpp"

#include <cmath>

namespace dem {

struct CgKernel {
    enum class Type { gaussian, lucy };
    Type type = Type::lucy;
    double width = 1.0; ///< m: a Gaussian's standard deviation, Lucy's cutoff

    static CgKernel make(Type t, double w) {
        CgKernel k;
        k.type = t, k.width = w;
        if (t == Type::gaussian) {
            const double cut = 3.0;
            k.norm_ = 1.0 / (std::pow(2.0 * kPi * w * w, 1.5) *
                             (std::erf(cut / std::sqrt(2.0)) -
                              std::sqrt(2.0 / kPi) * cut * std::exp(-0.5 * cut * cut)));
        } else {
            k.norm_ = 105.0 / (16.0 * kPi * w * w * w);
        }
        return k;
    }
    /// the distance beyond which phi is zero
    double cutoff() const { return type == Type::gaussian ? 3.0 * width : width; }
    /// phi at squared distance r2 (1/m^3)
    double operator()(double r2) const {
        if (type == Type::gaussian)
            return r2 < 9.0 * width * width ? norm_ * std::exp(-0.5 * r2 / (width * width)) : 0.0;
        if (r2 >= width * width) return 0.0;
        const double x = std::sqrt(r2) / width, y = 1.0 - x;
        return norm_ * y * y * y * (1.0 + 3.0 * x);
    }

  private:
    double norm_ = 1.0;
};

} // namespace dem
