// TriangleMesh::maybeWithinReach: the first, branch-free look at a candidate's triangles.
//
// The distance from a point q to a triangle (a, a + e0, a + e1) is the distance to its plane
// where q's projection falls inside (all barycentric coordinates >= 0), else the least distance
// to its three edges (each a clamped projection). All four are computed for every triangle and
// the right one selected, so that a block of triangles runs in vector lanes; the result differs
// from nearestOnTriangle's only by round-off, which the acceptance bound covers.
#include "mesh/TriangleMesh.hpp"

#include <algorithm>

namespace dem {

namespace {

constexpr std::size_t kBlock = 16;

// The frame's fields: a triangle's kStride numbers lie together (TriangleMesh::frame_), and
// a block's are copied across into one array per field for the lanes.
enum Field { Ax, Ay, Az, E0x, E0y, E0z, E1x, E1y, E1z, Nx, Ny, Nz, D00, D11, D01, InvDen, Inv00,
             Inv11, Inv22, kFields };
constexpr std::size_t kStride = 20;

// by value (std::clamp and std::min return references, which keep GCC from vectorising)
inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }
inline double least(double a, double b) { return a < b ? a : b; }

__attribute__((target_clones("avx512f", "avx2", "default"))) void
squaredDistances(const double* __restrict F, std::size_t n, double qx, double qy,
                 double qz, double* __restrict d2, double* __restrict scale) {
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double e0x = F[E0x * kBlock + k], e0y = F[E0y * kBlock + k], e0z = F[E0z * kBlock + k];
        const double e1x = F[E1x * kBlock + k], e1y = F[E1y * kBlock + k], e1z = F[E1z * kBlock + k];
        const double ax = qx - F[Ax * kBlock + k], ay = qy - F[Ay * kBlock + k], az = qz - F[Az * kBlock + k];
        const double d20 = ax * e0x + ay * e0y + az * e0z;
        const double d21 = ax * e1x + ay * e1y + az * e1z;
        const double d01 = F[D01 * kBlock + k];
        const double v = (F[D11 * kBlock + k] * d20 - d01 * d21) * F[InvDen * kBlock + k];
        const double w = (F[D00 * kBlock + k] * d21 - d01 * d20) * F[InvDen * kBlock + k];
        const double dn = ax * F[Nx * kBlock + k] + ay * F[Ny * kBlock + k] + az * F[Nz * kBlock + k];
        // & not &&: no branches, or GCC leaves the loop scalar
        const bool inside = (v >= 0.0) & (w >= 0.0) & (v + w <= 1.0);
        // edge a -> a + e0
        const double t0 = clamp01(d20 * F[Inv00 * kBlock + k]);
        const double r0x = ax - t0 * e0x, r0y = ay - t0 * e0y, r0z = az - t0 * e0z;
        // edge a -> a + e1
        const double t1 = clamp01(d21 * F[Inv11 * kBlock + k]);
        const double r1x = ax - t1 * e1x, r1y = ay - t1 * e1y, r1z = az - t1 * e1z;
        // edge a + e0 -> a + e1, along e2 = e1 - e0
        const double bx = ax - e0x, by = ay - e0y, bz = az - e0z;
        const double e2x = e1x - e0x, e2y = e1y - e0y, e2z = e1z - e0z;
        const double t2 = clamp01((bx * e2x + by * e2y + bz * e2z) * F[Inv22 * kBlock + k]);
        const double r2x = bx - t2 * e2x, r2y = by - t2 * e2y, r2z = bz - t2 * e2z;
        const double s0 = r0x * r0x + r0y * r0y + r0z * r0z;
        const double s1 = r1x * r1x + r1y * r1y + r1z * r1z;
        const double s2 = r2x * r2x + r2y * r2y + r2z * r2z;
        const double edge = least(s0, least(s1, s2));
        d2[k] = inside ? dn * dn : edge;
        scale[k] = ax * ax + ay * ay + az * az;
    }
}

} // namespace

void TriangleMesh::buildFrames() {
    const std::size_t nT = tri_.size();
    frame_.assign(kStride * nT, 0.0);
    for (std::size_t t = 0; t < nT; ++t) {
        auto set = [&](Field f, double value) { frame_[t * kStride + f] = value; };
        const Vec3& a = vertex_[tri_[t][0]];
        const Vec3 e0 = vertex_[tri_[t][1]] - a, e1 = vertex_[tri_[t][2]] - a;
        for (int k = 0; k < 3; ++k) {
            set(static_cast<Field>(Ax + k), a[k]);
            set(static_cast<Field>(E0x + k), e0[k]);
            set(static_cast<Field>(E1x + k), e1[k]);
            set(static_cast<Field>(Nx + k), normal_[t][k]);
        }
        const double d00 = e0.squaredNorm(), d11 = e1.squaredNorm(), d01 = e0.dot(e1);
        const double den = d00 * d11 - d01 * d01, d22 = (e1 - e0).squaredNorm();
        set(D00, d00);
        set(D11, d11);
        set(D01, d01);
        // degenerate triangles are in no candidate list; keep their numbers finite all the same
        set(InvDen, den > 0.0 ? 1.0 / den : 0.0);
        set(Inv00, d00 > 0.0 ? 1.0 / d00 : 0.0);
        set(Inv11, d11 > 0.0 ? 1.0 / d11 : 0.0);
        set(Inv22, d22 > 0.0 ? 1.0 / d22 : 0.0);
    }
}

std::size_t TriangleMesh::maybeWithinReach(const Vec3& c, double reach, const std::int32_t* among,
                                           std::size_t nAmong, std::int32_t* out) const {
    // Accept a little beyond the reach: the two ways of computing a distance differ by
    // round-off relative to the squared size of the vectors involved (|q - a|^2), far below
    // these bounds, so every triangle nearestOnTriangle finds within reach is kept.
    const double bound = reach * reach * (1.0 + 1e-6);
    alignas(64) double d2[kBlock], scale[kBlock];
    alignas(64) double F[kFields * kBlock];
    std::size_t m = 0;
    for (std::size_t k0 = 0; k0 < nAmong; k0 += kBlock) {
        const std::size_t nb = std::min(kBlock, nAmong - k0);
        for (std::size_t k = 0; k < nb; ++k) {
            const double* f = frame_.data() + static_cast<std::size_t>(among[k0 + k]) * kStride;
            for (std::size_t q = 0; q < kFields; ++q)
                F[q * kBlock + k] = f[q];
        }
        squaredDistances(F, nb, c.x(), c.y(), c.z(), d2, scale);
        for (std::size_t k = 0; k < nb; ++k)
            if (d2[k] <= bound + 1e-12 * scale[k]) out[m++] = among[k0 + k];
    }
    return m;
}

} // namespace dem
