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

double betaFunction(double x, double y) {
    return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y));
}

ShapeProperties shapeProperties(const Superquadric& s) {
    const double a = s.halfAxes.x(), b = s.halfAxes.y(), c = s.halfAxes.z();
    const double e1 = 2.0 / s.n1, e2 = 2.0 / s.n2;
    ShapeProperties p;
    p.volume = 2.0 * a * b * c * e1 * e2 * betaFunction(0.5 * e1 + 1.0, e1) *
               betaFunction(0.5 * e2, 0.5 * e2);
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
    return p;
}

} // namespace dem
