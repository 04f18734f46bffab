#include "shapes/Superquadric.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem {

namespace {

/// sign(t) |t|^p: the signed power of the superquadric parametrisation
double spow(double t, double p) {
    return std::copysign(std::pow(std::abs(t), p), t);
}

} // namespace

std::string Superquadric::problem() const {
    std::ostringstream s;
    if (!(halfAxes.minCoeff() > 0.0))
        s << "half axes must all be positive (got " << halfAxes.transpose() << ")";
    else if (!(n1 >= 2.0 && n2 >= 2.0))
        s << "exponents must be at least 2, a convex shape (got " << n1 << ", " << n2 << ")";
    else if (!(n1 <= 50.0 && n2 <= 50.0))
        s << "exponents above 50 are not supported (got " << n1 << ", " << n2 << ")";
    return s.str();
}

double Superquadric::insideFunction(const Vec3& p) const {
    const double xy =
        std::pow(std::abs(p.x() / halfAxes.x()), n2) + std::pow(std::abs(p.y() / halfAxes.y()), n2);
    return std::pow(xy, n1 / n2) + std::pow(std::abs(p.z() / halfAxes.z()), n1);
}

Vec3 Superquadric::surfacePoint(double eta, double omega) const {
    const double e1 = 2.0 / n1, e2 = 2.0 / n2;
    const double ce = spow(std::cos(eta), e1);
    return {halfAxes.x() * ce * spow(std::cos(omega), e2),
            halfAxes.y() * ce * spow(std::sin(omega), e2), halfAxes.z() * spow(std::sin(eta), e1)};
}

namespace {

/// Maximiser of A X + B Y (A, B >= 0) over X, Y >= 0 with X^n + Y^n = 1: X = A^(1/(n-1)) / S,
/// Y = B^(1/(n-1)) / S, S = (A^(n/(n-1)) + B^(n/(n-1)))^(1/n) (Lagrange); returns X, Y and the
/// maximum, which is the dual norm (A^q + B^q)^(1/q), q = n/(n-1).
struct Best2 {
    double x, y, value;
};
Best2 bestOnUnitCurve(double A, double B, double n) {
    if (A <= 0.0 && B <= 0.0) return {1.0, 0.0, 0.0};
    // scale out the larger so that the powers neither overflow nor underflow
    const double top = std::max(A, B);
    const double e = 1.0 / (n - 1.0);
    const double u = std::pow(A / top, e), v = std::pow(B / top, e);
    const double S = std::pow(std::pow(u, n) + std::pow(v, n), 1.0 / n);
    const double X = u / S, Y = v / S;
    return {X, Y, A * X + B * Y};
}

} // namespace

Vec3 Superquadric::support(const Vec3& d) const {
    // In scaled coordinates X = |x/a| ... the constraint is (X^n2 + Y^n2)^(n1/n2) + Z^n1 = 1:
    // within the xy plane the best direction solves the n2 problem; the split between the
    // plane (radius rho) and z solves the n1 problem with the plane's best value as weight.
    const double A = std::abs(d.x()) * halfAxes.x(), B = std::abs(d.y()) * halfAxes.y();
    const double C = std::abs(d.z()) * halfAxes.z();
    const Best2 plane = bestOnUnitCurve(A, B, n2);
    const Best2 split = bestOnUnitCurve(plane.value, C, n1);
    const double X = split.x * plane.x, Y = split.x * plane.y, Z = split.y;
    return {std::copysign(X * halfAxes.x(), d.x()), std::copysign(Y * halfAxes.y(), d.y()),
            std::copysign(Z * halfAxes.z(), d.z())};
}

double betaFunction(double x, double y) {
    return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y));
}

double superquadricVolume(const Superquadric& s) {
    const double e1 = 2.0 / s.n1, e2 = 2.0 / s.n2;
    return 2.0 * s.halfAxes.prod() * e1 * e2 * betaFunction(0.5 * e1 + 1.0, e1) *
           betaFunction(0.5 * e2, 0.5 * e2);
}

Superquadric superquadricOfEquivalentDiameter(double d, double bOverA, double cOverA, double n1,
                                              double n2) {
    const Superquadric unit{Vec3(1.0, bOverA, cOverA), n1, n2};
    const double a = std::cbrt(kPi / 6.0 * d * d * d / superquadricVolume(unit));
    return {a * unit.halfAxes, n1, n2};
}

ShapeProperties scaledProperties(const ShapeProperties& p, double f) {
    ShapeProperties q = p;
    q.volume *= f * f * f;
    q.principalInertia *= f * f * f * f * f;
    q.boundingRadius *= f;
    q.equivalentDiameter *= f;
    q.turningCompliance /= f * f * f; // lever^2 / inertia per unit density: m^2 / m^5
    return q;
}

ShapeProperties shapeProperties(const Superquadric& s) {
    const double a = s.halfAxes.x(), b = s.halfAxes.y(), c = s.halfAxes.z();
    const double e1 = 2.0 / s.n1, e2 = 2.0 / s.n2;
    ShapeProperties p;
    p.volume = superquadricVolume(s);
    // second moments per unit density: int x^2 dV = k a^2 Bxy, int z^2 dV = k c^2 Bz
    const double k = 0.5 * a * b * c * e1 * e2;
    const double bxy = betaFunction(1.5 * e2, 0.5 * e2) * betaFunction(0.5 * e1, 2.0 * e1 + 1.0);
    const double bz =
        4.0 * betaFunction(0.5 * e2, 0.5 * e2 + 1.0) * betaFunction(1.5 * e1, e1 + 1.0);
    const double xx = k * a * a * bxy, yy = k * b * b * bxy, zz = k * c * c * bz;
    p.principalInertia = Vec3(yy + zz, xx + zz, xx + yy);
    p.equivalentDiameter = std::cbrt(6.0 * p.volume / kPi);

    // Farthest surface point: by symmetry in the first octant of (eta, omega); a grid, then
    // five zooms around the best point (the distance is smooth in the parameters).
    double bestR2 = 0.0, bestEta = 0.0, bestOmega = 0.0;
    double lo1 = 0.0, hi1 = 0.5 * kPi, lo2 = 0.0, hi2 = 0.5 * kPi;
    constexpr int kGrid = 48;
    for (int zoom = 0; zoom < 6; ++zoom) {
        for (int i = 0; i <= kGrid; ++i)
            for (int j = 0; j <= kGrid; ++j) {
                const double eta = lo1 + (hi1 - lo1) * i / kGrid;
                const double omega = lo2 + (hi2 - lo2) * j / kGrid;
                const double r2 = s.surfacePoint(eta, omega).squaredNorm();
                if (r2 > bestR2) bestR2 = r2, bestEta = eta, bestOmega = omega;
            }
        const double w1 = 2.0 * (hi1 - lo1) / kGrid, w2 = 2.0 * (hi2 - lo2) / kGrid;
        lo1 = std::max(0.0, bestEta - w1), hi1 = std::min(0.5 * kPi, bestEta + w1);
        lo2 = std::max(0.0, bestOmega - w2), hi2 = std::min(0.5 * kPi, bestOmega + w2);
    }
    // a bound must not fall short: the search converges from below, so add a sliver
    p.boundingRadius = std::sqrt(bestR2) * (1.0 + 1e-9);

    // Largest turning compliance of a blow: over the surface, (x cross n) . J^-1 (x cross n)
    // with n the normal at x. Searched over normals (x is then the support point), in the
    // first octant (the quadratic form is even in every component), grid and zooms as above;
    // 1 % added because the support point moves fast near flat faces, between grid points.
    double best = 0.0;
    double bestA = 0.0, bestB = 0.0;
    lo1 = 0.0, hi1 = 0.5 * kPi, lo2 = 0.0, hi2 = 0.5 * kPi;
    const Vec3 invJ = p.principalInertia.cwiseInverse();
    for (int zoom = 0; zoom < 6; ++zoom) {
        for (int i = 0; i <= kGrid; ++i)
            for (int j = 0; j <= kGrid; ++j) {
                const double eta = lo1 + (hi1 - lo1) * i / kGrid;
                const double omega = lo2 + (hi2 - lo2) * j / kGrid;
                const Vec3 n(std::cos(eta) * std::cos(omega), std::cos(eta) * std::sin(omega),
                             std::sin(eta));
                const Vec3 lever = s.support(n).cross(n);
                const double c = lever.cwiseProduct(lever).dot(invJ);
                if (c > best) best = c, bestA = eta, bestB = omega;
            }
        const double w1 = 2.0 * (hi1 - lo1) / kGrid, w2 = 2.0 * (hi2 - lo2) / kGrid;
        lo1 = std::max(0.0, bestA - w1), hi1 = std::min(0.5 * kPi, bestA + w1);
        lo2 = std::max(0.0, bestB - w2), hi2 = std::min(0.5 * kPi, bestB + w2);
    }
    p.turningCompliance = 1.01 * best;
    return p;
}

} // namespace dem
