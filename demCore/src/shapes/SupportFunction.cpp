#include "shapes/SupportFunction.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

/// N(u, v) = (u^q + v^q)^(1/q) for u, v >= 0 with its gradient and Hessian. With ru = u / N:
/// dN/du = ru^(q-1), d2N/du2 = (q-1)/N (ru^(q-2) - ru^(2q-2)), d2N/dudv = -(q-1)/N gu gv.
/// ru^(q-2) grows without bound as ru -> 0 when q < 2 (a flat face); it is capped.
struct DualNorm2 {
    double value = 0.0;
    double g[2] = {0.0, 0.0};
    double H[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
};

DualNorm2 dualNorm2(double q, double u, double v, double cap) {
    DualNorm2 r;
    const double top = std::max(u, v);
    if (top <= 0.0) return r;
    double t[2];
    if (q == 2.0) {
        r.value = std::sqrt(u * u + v * v);
        r.g[0] = u / r.value, r.g[1] = v / r.value;
        t[0] = t[1] = 1.0;
    } else {
        // scaled by the larger so that the powers neither overflow nor underflow. The gradient
        // needs no further power: ru^(q-1) = pu N / (u (pu + pv)) with pu = (u/top)^q.
        auto power = [&](double x) {
            return x == top ? 1.0 : x > 0.0 ? std::exp2(q * std::log2(x / top)) : 0.0;
        };
        const double pu = power(u), pv = power(v);
        const double sum = pu + pv;
        r.value = top * std::exp2(std::log2(sum) / q);
        const double k = r.value / sum;
        r.g[0] = u > 0.0 ? pu * k / u : 0.0;
        r.g[1] = v > 0.0 ? pv * k / v : 0.0;
        // ru^(q-2) = g / ru
        t[0] = u > 0.0 ? std::min(r.g[0] * r.value / u, cap) : cap;
        t[1] = v > 0.0 ? std::min(r.g[1] * r.value / v, cap) : cap;
    }
    const double k = (q - 1.0) / r.value;
    r.H[0][0] = k * (t[0] - r.g[0] * r.g[0]);
    r.H[1][1] = k * (t[1] - r.g[1] * r.g[1]);
    r.H[0][1] = r.H[1][0] = -k * r.g[0] * r.g[1];
    return r;
}

} // namespace

namespace {

/// Puts the signs of z back and scales by the half-axes: point = D S g, hessian = D S H S D.
SupportValue assemble(const Vec3& ax, const Vec3& z, double h, const double g[3],
                      const double H[3][3]) {
    SupportValue sv;
    sv.h = h;
    const double sign[3] = {z.x() < 0.0 ? -1.0 : 1.0, z.y() < 0.0 ? -1.0 : 1.0,
                            z.z() < 0.0 ? -1.0 : 1.0};
    for (int a = 0; a < 3; ++a) {
        sv.point[a] = ax[a] * sign[a] * g[a];
        for (int b = 0; b < 3; ++b)
            sv.hessian(a, b) = ax[a] * ax[b] * sign[a] * sign[b] * H[a][b];
    }
    return sv;
}

/// One exponent (Cleary's form): the Hessian D S H_w S D of assemble() with H_w = k (diag(t) -
/// g g^T) is k (diag(a^2 t) - p p^T), p the support point, so it needs no 3 x 3 matrix.
SupportValue oneExponentSupport(const Superquadric& s, const Vec3& d) {
    const SupportForm f = oneExponentSupportForm(s, d);
    SupportValue sv;
    sv.h = f.h;
    sv.point = f.point;
    sv.hessian = -f.k * f.point * f.point.transpose();
    sv.hessian.diagonal() += f.k * f.diagonal;
    return sv;
}

} // namespace

SupportForm oneExponentSupportForm(const Superquadric& s, const Vec3& d) {
    const Vec3& ax = s.halfAxes;
    const double q = s.n1 / (s.n1 - 1.0);
    const double z[3] = {ax.x() * d.x(), ax.y() * d.y(), ax.z() * d.z()};
    const double w[3] = {std::abs(z[0]), std::abs(z[1]), std::abs(z[2])};
    const double top = std::max({w[0], w[1], w[2]});
    const double cap = kFlatCurvatureRatio;
    double g[3] = {0, 0, 0}, t[3] = {cap, cap, cap}, h = 0.0;
    if (q == 2.0) {
        h = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        for (int a = 0; a < 3; ++a)
            g[a] = w[a] / h, t[a] = 1.0;
    } else if (top > 0.0) {
        // powers as exp2(q log2 x): cheaper than pow, and as accurate for x in (0, 1]; the
        // largest component's is 1
        double P[3], sum = 0.0;
        for (int a = 0; a < 3; ++a)
            sum += (P[a] = w[a] == top  ? 1.0
                           : w[a] > 0.0 ? std::exp2(q * std::log2(w[a] / top))
                                        : 0.0);
        h = top * std::exp2(std::log2(sum) / q);
        const double k = h / sum;
        for (int a = 0; a < 3; ++a)
            if (P[a] > 0.0) {
                g[a] = P[a] * k / w[a];                // (w/h)^(q-1)
                t[a] = std::min(g[a] * h / w[a], cap); // (w/h)^(q-2)
            }
    }
    SupportForm f;
    f.h = h;
    f.k = h > 0.0 ? (q - 1.0) / h : 0.0;
    for (int a = 0; a < 3; ++a) {
        f.point[a] = (z[a] < 0.0 ? -ax[a] : ax[a]) * g[a];
        f.diagonal[a] = ax[a] * ax[a] * t[a];
    }
    return f;
}

SupportValue superquadricSupport(const Superquadric& s, const Vec3& d) {
    const Vec3& ax = s.halfAxes;
    const double q1 = s.n1 / (s.n1 - 1.0), q2 = s.n2 / (s.n2 - 1.0);
    // everything is worked out on w = |z| and the signs put back at the end
    const Vec3 z = ax.cwiseProduct(d);
    if (s.n1 == s.n2) return oneExponentSupport(s, d);
    const double cap = kFlatCurvatureRatio;
    const double w[3] = {std::abs(z.x()), std::abs(z.y()), std::abs(z.z())};

    const DualNorm2 plane = dualNorm2(q2, w[0], w[1], cap);
    const DualNorm2 out = dualNorm2(q1, plane.value, w[2], cap);

    double g[3] = {out.g[0] * plane.g[0], out.g[0] * plane.g[1], out.g[1]};
    // H_w = J^T H_out J + dh/drho H_plane, J = d(rho, w3)/dw = [[g_plane, 0], [0, 0, 1]]
    double H[3][3];
    const double J[2][3] = {{plane.g[0], plane.g[1], 0.0}, {0.0, 0.0, 1.0}};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double v = 0.0;
            for (int k = 0; k < 2; ++k)
                for (int l = 0; l < 2; ++l)
                    v += J[k][a] * out.H[k][l] * J[l][b];
            H[a][b] = v;
        }
    if (plane.value > 0.0) {
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                H[a][b] += out.g[0] * plane.H[a][b];
    } else {
        // along the body z axis: the xy curvature of a face with q1 < 2 is flat (capped); of an
        // n1 = 2 rim it is the limit (q1-1)/h of the plane's norm, the same in every direction
        const double flat = q1 == 2.0 ? 1.0 / out.value : cap / std::max(out.value, 1e-300);
        H[0][0] += flat;
        H[1][1] += flat;
    }
    return assemble(ax, z, out.value, g, H);
}

Vec3 superquadricSupportPoint(const Superquadric& s, const Vec3& d) {
    // one exponent: no Hessian needed
    return s.n1 == s.n2 ? oneExponentSupportForm(s, d).point : superquadricSupport(s, d).point;
}

SupportValue sphereSupport(double r, const Vec3& d) {
    SupportValue sv;
    sv.h = r;
    sv.point = r * d;
    sv.hessian = r * (Mat3::Identity() - d * d.transpose());
    return sv;
}

} // namespace dem
