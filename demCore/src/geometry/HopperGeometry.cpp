#include "geometry/HopperGeometry.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

double hopperTopHalfSize(const HopperSpec& h) {
    return 0.5 * h.outletSize + h.height * std::tan(h.halfAngle * kPi / 180.0);
}

namespace {

/// a + (b - a) f, exactly b at f = 1 (so that parts meeting there weld)
double lerp(double a, double b, double f) {
    return f == 1.0 ? b : a + (b - a) * f;
}

} // namespace

std::vector<Triangle> hopperTriangles(const HopperSpec& h) {
    if (!(h.outletSize > 0) || !(h.height > 0) || !(h.halfAngle > 0 && h.halfAngle < 89) ||
        h.binHeight < 0 || (h.kind == HopperSpec::Kind::Wedge && !(h.length > 0)))
        throw CaseError("hopper: outlet size, height (and wedge length) must be positive, the "
                        "half-angle in (0, 89) degrees and the bin height >= 0");
    std::vector<Triangle> out;
    const Vec3 o = h.outlet;
    const double r0 = 0.5 * h.outletSize, r1 = hopperTopHalfSize(h);
    const double z1 = h.height, z2 = h.height + h.binHeight;
    if (h.kind == HopperSpec::Kind::Conical) {
        // rings: the cone in slices about as tall as a facet is wide, then the bin
        const int n = std::max(12, h.segments);
        const double facet = 2.0 * kPi * r1 / n;
        const int coneSlices = std::max(1, static_cast<int>(std::round(h.height / facet)));
        const int binSlices =
            h.binHeight > 0 ? std::max(1, static_cast<int>(std::round(h.binHeight / facet))) : 0;
        std::vector<std::pair<double, double>> rings; // (radius, z)
        for (int s = 0; s <= coneSlices; ++s) {
            const double f = static_cast<double>(s) / coneSlices;
            rings.push_back({lerp(r0, r1, f), z1 * f});
        }
        for (int s = 1; s <= binSlices; ++s)
            rings.push_back({r1, z1 + (z2 - z1) * s / binSlices});
        auto at = [&](std::size_t ring, int k) {
            const double a = 2.0 * kPi * (k % n) / n;
            return Vec3(o + Vec3(rings[ring].first * std::cos(a), rings[ring].first * std::sin(a),
                                 rings[ring].second));
        };
        for (std::size_t r = 0; r + 1 < rings.size(); ++r)
            for (int k = 0; k < n; ++k) // counter-clockwise seen from above: normals inward
                addQuad(out, at(r, k), at(r + 1, k), at(r + 1, k + 1), at(r, k + 1));
    } else {
        const double L = 0.5 * h.length;
        // the inclined walls at x = -/+ (r0 .. r1), divided along y and up the slope
        const int ny = std::max(1, static_cast<int>(std::round(h.length / (0.25 * r1 + r0))));
        const int nz = std::max(1, static_cast<int>(std::round(h.height / (0.25 * r1 + r0))));
        auto wall = [&](double side, double zBot, double zTop, double xBot, double xTop, int nzz) {
            for (int i = 0; i < ny; ++i)
                for (int k = 0; k < nzz; ++k) {
                    const double y0 = -L + 2 * L * i / ny, y1 = -L + 2 * L * (i + 1) / ny;
                    const double fa = static_cast<double>(k) / nzz, fb = (k + 1.0) / nzz;
                    const double za = lerp(zBot, zTop, fa), zb = lerp(zBot, zTop, fb);
                    const double xa = side * lerp(xBot, xTop, fa), xb = side * lerp(xBot, xTop, fb);
                    const Vec3 a = o + Vec3(xa, y0, za), b = o + Vec3(xa, y1, za),
                               c = o + Vec3(xb, y1, zb), d = o + Vec3(xb, y0, zb);
                    if (side < 0)
                        addQuad(out, a, b, c, d);
                    else
                        addQuad(out, a, d, c, b);
                }
        };
        wall(-1, 0, z1, r0, r1, nz);
        wall(+1, 0, z1, r0, r1, nz);
        const int nb =
            h.binHeight > 0
                ? std::max(1, static_cast<int>(std::round(h.binHeight / (0.25 * r1 + r0))))
                : 0;
        if (nb > 0) {
            wall(-1, z1, z2, r1, r1, nb);
            wall(+1, z1, z2, r1, r1, nb);
        }
        // end walls at y = -/+L: the trapezoid and the bin's rectangle, in strips
        for (const double y : {-L, L}) {
            auto strip = [&](double zBot, double zTop, double xBot, double xTop, int nzz) {
                for (int k = 0; k < nzz; ++k) {
                    const double fa = static_cast<double>(k) / nzz, fb = (k + 1.0) / nzz;
                    const double za = lerp(zBot, zTop, fa), zb = lerp(zBot, zTop, fb);
                    const double xa = lerp(xBot, xTop, fa), xb = lerp(xBot, xTop, fb);
                    const Vec3 a = o + Vec3(-xa, y, za), b = o + Vec3(xa, y, za),
                               c = o + Vec3(xb, y, zb), d = o + Vec3(-xb, y, zb);
                    if (y > 0) // facing the material, which lies between the end walls
                        addQuad(out, a, b, c, d);
                    else
                        addQuad(out, a, d, c, b);
                }
            };
            strip(0, z1, r0, r1, nz);
            if (nb > 0) strip(z1, z2, r1, r1, nb);
        }
    }
    return out;
}

double hopperTriangleEstimate(const HopperSpec& h) {
    if (!(h.outletSize > 0) || !(h.height > 0) || !(h.halfAngle > 0 && h.halfAngle < 89))
        return 0.0; // hopperTriangles refuses it
    const double r0 = 0.5 * h.outletSize, r1 = hopperTopHalfSize(h);
    auto slices = [](double length, double step) {
        return length > 0 ? std::max(1.0, std::round(length / step)) : 0.0;
    };
    if (h.kind == HopperSpec::Kind::Conical) {
        const double n = std::max(12, h.segments);
        const double facet = 2.0 * kPi * r1 / n;
        return 2.0 * n * (slices(h.height, facet) + slices(h.binHeight, facet));
    }
    const double step = 0.25 * r1 + r0;
    const double ny = slices(h.length, step),
                 up = slices(h.height, step) + slices(h.binHeight, step);
    return 4.0 * ny * up + 4.0 * up; // the two inclined walls and the two ends, two a panel
}

} // namespace dem
