#include "geometry/MillGeometry.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace dem {

namespace {

/// Two unit vectors square to the axis, completing a right-handed frame (u, v, axis).
void frameAbout(const Vec3& axis, Vec3& u, Vec3& v) {
    const Vec3 a = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    u = a.cross(axis).normalized();
    v = axis.cross(u);
}

} // namespace

double lifterBaseWidth(const MillSpec& m) {
    const LifterSpec& L = m.lifters;
    const double R = 0.5 * m.diameter;
    const double t = std::tan(L.faceAngle * kPi / 180.0);
    // a face runs from the top corner (radius R - h at the bar's centre line, w/2 to the side)
    // down to the shell; its foot is where the slanted line meets the circle
    double half = 0.5 * L.topWidth;
    for (int it = 0; it < 50; ++it) {
        const double beta = std::asin(std::min(half / R, 1.0));
        const double drop = R * std::cos(beta) - (R - L.height);
        half = 0.5 * L.topWidth + drop * t;
    }
    return 2.0 * half;
}

bool liftersFit(const MillSpec& m) {
    if (m.lifters.count <= 0) return true;
    const double beta = std::asin(std::min(lifterBaseWidth(m) / m.diameter, 1.0)); // half a foot
    return 2.0 * beta * m.lifters.count < 2.0 * kPi;
}

std::vector<Eigen::Vector2d> millProfile(const MillSpec& m) {
    const double R = 0.5 * m.diameter;
    const LifterSpec& L = m.lifters;
    std::vector<Eigen::Vector2d> poly;
    auto onCircle = [&](double a) { return Eigen::Vector2d(R * std::cos(a), R * std::sin(a)); };
    if (L.count <= 0) {
        for (int k = 0; k < m.segments; ++k)
            poly.push_back(onCircle(2.0 * kPi * k / m.segments));
        return poly;
    }
    const double half = 0.5 * lifterBaseWidth(m);
    const double beta = std::asin(half / R); // half the angle a lifter's foot covers
    const double pitch = 2.0 * kPi / L.count;
    if (!liftersFit(m))
        throw CaseError("mill: " + std::to_string(L.count) + " lifters of base width " +
                        std::to_string(2 * half) + " m do not fit around the shell");
    // arc facets between lifters: about as fine as `segments` around the whole shell
    const int arcSegs =
        std::max(1, static_cast<int>(std::ceil(m.segments * (pitch - 2.0 * beta) / (2.0 * kPi))));
    for (int k = 0; k < L.count; ++k) {
        const double c = k * pitch;
        const Eigen::Vector2d er(std::cos(c), std::sin(c)), et(-std::sin(c), std::cos(c));
        poly.push_back(onCircle(c - beta));
        poly.push_back((R - L.height) * er - 0.5 * L.topWidth * et);
        poly.push_back((R - L.height) * er + 0.5 * L.topWidth * et);
        poly.push_back(onCircle(c + beta));
        // the arc to the next lifter (its end point is the next lifter's first foot)
        for (int s = 1; s < arcSegs; ++s)
            poly.push_back(onCircle(c + beta + (pitch - 2.0 * beta) * s / arcSegs));
    }
    return poly;
}

std::vector<Triangle> millTriangles(const MillSpec& m) {
    if (!(m.diameter > 0) || !(m.length > 0))
        throw CaseError("mill: diameter and length must be positive");
    if (m.lifters.count > 0 && (!(m.lifters.height > 0) || !(m.lifters.height < 0.5 * m.diameter) ||
                                m.lifters.topWidth < 0 || std::abs(m.lifters.faceAngle) >= 80))
        throw CaseError(
            "mill: lifters need 0 < height < radius, topWidth >= 0 and |faceAngle| < 80");
    const std::vector<Eigen::Vector2d> poly = millProfile(m);
    Vec3 u, v;
    const Vec3 axis = m.axis.normalized();
    frameAbout(axis, u, v);
    auto place = [&](const Eigen::Vector2d& q, double s) {
        return Vec3(m.centre + q.x() * u + q.y() * v + s * axis);
    };
    // slices along the length, about as long as a shell facet is wide
    const double facet = kPi * m.diameter / std::max<std::size_t>(poly.size(), 3);
    const int slices = std::max(1, static_cast<int>(std::round(m.length / facet)));
    std::vector<Triangle> out;
    const std::size_t n = poly.size();
    for (int s = 0; s < slices; ++s) {
        const double s0 = -0.5 * m.length + m.length * s / slices;
        const double s1 = -0.5 * m.length + m.length * (s + 1) / slices;
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d& a = poly[k];
            const Eigen::Vector2d& b = poly[(k + 1) % n];
            // the polygon runs counter-clockwise about the axis: this order faces inwards
            out.push_back({place(a, s0), place(b, s1), place(b, s0)});
            out.push_back({place(a, s0), place(a, s1), place(b, s1)});
        }
    }
    if (m.endWalls) {
        // rings of the profile scaled towards the axis (it is star-shaped about it: lifters
        // are radial bars), so that the end walls' triangles are no bigger than the shell's
        // and the search grid stays fine; a fan closes the innermost ring
        const int rings = std::max(1, static_cast<int>(std::round(0.5 * m.diameter / facet)));
        auto ring = [&](int r, std::size_t k) -> Eigen::Vector2d {
            return (static_cast<double>(r) / rings) * poly[k % n];
        };
        for (const double s : {-0.5 * m.length, 0.5 * m.length}) {
            const bool low = s < 0.0; // facing +axis at the low end, -axis at the high end
            auto tri = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c) {
                if (low)
                    out.push_back({place(a, s), place(b, s), place(c, s)});
                else
                    out.push_back({place(a, s), place(c, s), place(b, s)});
            };
            for (std::size_t k = 0; k < n; ++k) {
                tri(Eigen::Vector2d(0, 0), ring(1, k), ring(1, k + 1));
                for (int r = 1; r < rings; ++r) {
                    tri(ring(r, k), ring(r + 1, k), ring(r + 1, k + 1));
                    tri(ring(r, k), ring(r + 1, k + 1), ring(r, k + 1));
                }
            }
        }
    }
    return out;
}

double millTriangleEstimate(const MillSpec& m) {
    // in doubles: the inputs may ask for more than any integer holds
    const double lifters = std::max(0, m.lifters.count);
    const double n = std::max(3.0, static_cast<double>(m.segments) + 4.0 * lifters);
    const double facet = kPi * m.diameter / n;
    const double slices = std::max(1.0, std::round(m.length / facet));
    const double rings = std::max(1.0, std::round(0.5 * m.diameter / facet));
    return 2.0 * n * slices + (m.endWalls ? 2.0 * n * (2.0 * rings - 1.0) : 0.0);
}

} // namespace dem
