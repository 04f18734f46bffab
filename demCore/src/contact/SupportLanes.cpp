#include "contact/SupportLanes.hpp"

#include "core/VectorMath.hpp"
#include "shapes/SupportFunction.hpp"

#include "core/BatchIsa.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

namespace {

constexpr std::size_t W = SupportLanes::kLanes;

/// Each lane's start direction made unit: the guess along itself, or where it is zero the
/// centre line (d, or +z for coincident centres), as ShapeContact.cpp's startOf has it.
DEM_ALWAYS_INLINE void startLanes(SupportLanes& L, std::size_t n) {
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double gx = L.u[0][k], gy = L.u[1][k], gz = L.u[2][k];
        const double dx = L.d[0][k], dy = L.d[1][k], dz = L.d[2][k];
        const double gn = std::sqrt(gx * gx + gy * gy + gz * gz);
        const double dn = std::sqrt(dx * dx + dy * dy + dz * dz);
        const bool warm = gn > 0.0, apart = dn > 0.0;
        const double invG = 1.0 / (warm ? gn : 1.0), invD = 1.0 / (apart ? dn : 1.0);
        const double cx = apart ? dx * invD : 0.0, cy = apart ? dy * invD : 0.0;
        const double cz = apart ? dz * invD : 1.0;
        L.u[0][k] = warm ? gx * invG : cx;
        L.u[1][k] = warm ? gy * invG : cy;
        L.u[2][k] = warm ? gz * invG : cz;
    }
}

/// The tangent basis t1, t2 at each lane's u (ShapeContact.cpp's tangentBasis).
DEM_ALWAYS_INLINE void tangentLanes(SupportLanes& L, std::size_t n) {
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double ux = L.u[0][k], uy = L.u[1][k], uz = L.u[2][k];
        // a = x unless u is near it, else y: then |a - (a.u) u| >= 0.6
        const bool nearX = std::abs(ux) >= 0.6;
        const double ax = nearX ? 0.0 : 1.0, ay = nearX ? 1.0 : 0.0;
        const double dot = ax * ux + ay * uy;
        const double vx = ax - dot * ux, vy = ay - dot * uy, vz = -dot * uz;
        const double inv = 1.0 / std::sqrt(vx * vx + vy * vy + vz * vz);
        const double t1x = vx * inv, t1y = vy * inv, t1z = vz * inv;
        L.t[0][0][k] = t1x, L.t[0][1][k] = t1y, L.t[0][2][k] = t1z;
        L.t[1][0][k] = uy * t1z - uz * t1y;
        L.t[1][1][k] = uz * t1x - ux * t1z;
        L.t[1][2][k] = ux * t1y - uy * t1x;
    }
}

/// One lane's one-exponent superquadric (half-axes A, exponent nExp) along the body-frame unit
/// direction db, as SupportFunction.cpp's oneExponentSupportForm but without branches: the
/// support value h, the support point pb (body frame) and the curvature's parts, the Hessian
/// being kh (diag(D) - pb pb^T). Shared by the narrow phase's lanes and the flat walls' (what a
/// caller does not use, the compiler drops).
DEM_ALWAYS_INLINE void oneExponentLane(const double A[3], double nExp, const double db[3],
                                       double& h, double pb[3], double D[3], double& kh) {
    constexpr double cap = kFlatCurvatureRatio;
    // the dual exponent q = n / (n - 1) and 1 / q, divided here in vector lanes
    const double q = nExp / (nExp - 1.0), invQ = (nExp - 1.0) / nExp;
    double z[3], w[3];
    for (int a = 0; a < 3; ++a)
        z[a] = A[a] * db[a], w[a] = std::abs(z[a]);
    // h = || w ||_q = top (1 + r1^q + r2^q)^(1/q), r = the two others over the largest
    // (top): two powers and one for the sum. Sorted without branches: lo <= mid <= top
    const double top = std::max(w[0], std::max(w[1], w[2]));
    const double lo = std::min(w[0], std::min(w[1], w[2]));
    const double mid = (w[0] + w[1] + w[2] - top) - lo;
    const bool any = top > 0.0;
    const double invTop = 1.0 / (any ? top : 1.0);
    // a ratio below 1e-150 counts as zero (its power would be below the smallest normal
    // number); at or below it the power is not taken (no log of zero)
    const double rMid = mid * invTop, rLo = lo * invTop;
    const double pMid = rMid > 1e-150 ? exp2Lanes(q * log2Lanes(rMid)) : 0.0;
    const double pLo = rLo > 1e-150 ? exp2Lanes(q * log2Lanes(rLo)) : 0.0;
    const double sum = 1.0 + pMid + pLo;
    const double invSum = 1.0 / sum;
    const double hq = top * exp2Lanes(log2Lanes(sum) * invQ);
    // each component's power back in its place: (w/top)^q = 1 for the largest (the first
    // of equal ones takes it; ties give equal powers anyway)
    double P[3], invW[3];
    for (int a = 0; a < 3; ++a) {
        P[a] = w[a] == top ? 1.0 : w[a] == lo ? pLo : pMid;
        invW[a] = 1.0 / (w[a] > 0.0 ? w[a] : 1.0);
    }
    const double kq = hq * invSum;
    // q = 2 (ellipsoids and spheres) needs no powers
    const bool q2 = q == 2.0;
    const double h2 = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double invH2 = 1.0 / (h2 > 0.0 ? h2 : 1.0);
    h = q2 ? h2 : any ? hq : 0.0;
    double g[3], t[3];
    for (int a = 0; a < 3; ++a) {
        // (w/h)^(q-1); zero where P is (kq and invW are finite), and everywhere when w = 0
        // (then hq and kq are): no select needed, which keeps the loop free of branches
        const double gq = P[a] * kq * invW[a];
        const double tq = P[a] > 0.0 ? std::min(gq * hq * invW[a], cap) : cap;
        g[a] = q2 ? w[a] * invH2 : gq;
        t[a] = q2 ? 1.0 : any ? tq : cap;
    }
    kh = h > 0.0 ? (q - 1.0) / (h > 0.0 ? h : 1.0) : 0.0;
    for (int a = 0; a < 3; ++a) {
        pb[a] = (z[a] < 0.0 ? -A[a] : A[a]) * g[a];
        D[a] = A[a] * A[a] * t[a];
    }
}

/// One body of every lane, along s u (s = 1 for i, -1 for j): its support value into `value`,
/// its support point into L.p[side], its curvature on the tangents into c11, c12, c22
/// (SupportFunction.cpp's oneExponentSupportForm, then ShapeContact.cpp's addSupport).
template <int side>
DEM_ALWAYS_INLINE void bodyLanes(SupportLanes& L, std::size_t n, double* value, double* c11,
                                 double* c12, double* c22, double* outer) {
    const SupportLanes::Body& b = L.body[side];
    constexpr double s = side == 0 ? 1.0 : -1.0;
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double dir[3] = {s * L.u[0][k], s * L.u[1][k], s * L.u[2][k]};
        const double t1[3] = {L.t[0][0][k], L.t[0][1][k], L.t[0][2][k]};
        const double t2[3] = {L.t[1][0][k], L.t[1][1][k], L.t[1][2][k]};
        double R[9];
        for (int r = 0; r < 9; ++r)
            R[r] = b.R[r][k];
        // into the body frame: R^T v, row a of R^T being column a of R
        double db[3], a1[3], a2[3];
        for (int a = 0; a < 3; ++a) {
            db[a] = R[a] * dir[0] + R[3 + a] * dir[1] + R[6 + a] * dir[2];
            a1[a] = R[a] * t1[0] + R[3 + a] * t1[1] + R[6 + a] * t1[2];
            a2[a] = R[a] * t2[0] + R[3 + a] * t2[1] + R[6 + a] * t2[2];
        }
        const double A[3] = {b.ax[0][k], b.ax[1][k], b.ax[2][k]};
        double h, pb[3], D[3], kh;
        oneExponentLane(A, b.n[k], db, h, pb, D, kh);
        double w[3];
        for (int a = 0; a < 3; ++a)
            w[a] = std::abs(A[a] * db[a]);
        // the support point back in the world, and the curvature k (diag(D) - p p^T) on the
        // tangents (p.a taken on the world point along t)
        double p[3];
        for (int r = 0; r < 3; ++r)
            p[r] = R[3 * r] * pb[0] + R[3 * r + 1] * pb[1] + R[3 * r + 2] * pb[2];
        const double p1 = p[0] * t1[0] + p[1] * t1[1] + p[2] * t1[2];
        const double p2 = p[0] * t2[0] + p[1] * t2[1] + p[2] * t2[2];
        const double D11 = D[0] * a1[0] * a1[0] + D[1] * a1[1] * a1[1] + D[2] * a1[2] * a1[2];
        const double D12 = D[0] * a1[0] * a2[0] + D[1] * a1[1] * a2[1] + D[2] * a1[2] * a2[2];
        const double D22 = D[0] * a2[0] * a2[0] + D[1] * a2[1] * a2[1] + D[2] * a2[2] * a2[2];
        // a sphere: h = r, p = r dir, r (I - dir dir^T) on the unit tangents
        const double r = b.sphere[k];
        const bool sphere = r > 0.0;
        value[k] = sphere ? r : h;
        // a bound of h with no powers: the bounding box's or sphere's support, the smaller
        const double box = w[0] + w[1] + w[2];
        outer[k] = sphere ? r : std::min(box, b.bound[k]);
        for (int a = 0; a < 3; ++a)
            L.p[side][a][k] = sphere ? r * dir[a] : p[a];
        c11[k] = sphere ? r : kh * (D11 - p1 * p1);
        c12[k] = sphere ? 0.0 : kh * (D12 - p1 * p2);
        c22[k] = sphere ? r : kh * (D22 - p2 * p2);
    }
}

/// The first pass of Search::newton on each lane's evaluation (the same tests in the same
/// order): apart, converged, or a step on the quadratic model; else the scalar search goes on.
DEM_ALWAYS_INLINE void firstStepLanes(SupportLanes& L, std::size_t n) {
    constexpr double kModelSlide = 1e-3; // ShapeContact.cpp's: of the size
    const double tolerance = L.tolerance, modelTolerance = L.modelTolerance;
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double g = L.g[k], size = L.size[k];
        const double tol = tolerance * size;
        double t1[3], t2[3], r[3];
        for (int a = 0; a < 3; ++a) {
            t1[a] = L.t[0][a][k], t2[a] = L.t[1][a][k];
            r[a] = L.p[0][a][k] - L.p[1][a][k] - L.d[a][k]; // gradient of g in R^3
        }
        const double g1 = t1[0] * r[0] + t1[1] * r[1] + t1[2] * r[2];
        const double g2 = t2[0] * r[0] + t2[1] * r[1] + t2[2] * r[2];
        const bool apart = g < 0.0;
        const bool flat = g1 * g1 + g2 * g2 <= tol * tol;
        const double a = L.h[0][k] - g, b = L.h[1][k], c = L.h[2][k] - g;
        const double det = a * c - b * b;
        const bool definite = (a > 0.0) & (c > 0.0) & (det > 0.0); // (& not &&: no branches)
        const double invDet = 1.0 / (definite ? det : 1.0);
        const double x1 = -(c * g1 - b * g2) * invDet, x2 = -(a * g2 - b * g1) * invDet;
        const double decrement = -(g1 * x1 + g2 * x2);
        const bool converged = definite & (decrement <= tol);
        // the step on the quadratic model (Search::modelStep)
        const double i11 = L.hi[0][k], i12 = L.hi[1][k], i22 = L.hi[2][k];
        const double j11 = L.h[0][k] - i11, j12 = L.h[1][k] - i12, j22 = L.h[2][k] - i22;
        const double sI1 = i11 * x1 + i12 * x2, sI2 = i12 * x1 + i22 * x2;
        const double sJ1 = j11 * x1 + j12 * x2, sJ2 = j12 * x1 + j22 * x2;
        double slideI[3], slideJ[3], uNew[3];
        for (int e = 0; e < 3; ++e) {
            slideI[e] = sI1 * t1[e] + sI2 * t2[e];
            slideJ[e] = sJ1 * t1[e] + sJ2 * t2[e];
            uNew[e] = L.u[e][k] + x1 * t1[e] + x2 * t2[e];
        }
        const double slide2 = slideI[0] * slideI[0] + slideI[1] * slideI[1] +
                              slideI[2] * slideI[2] + slideJ[0] * slideJ[0] +
                              slideJ[1] * slideJ[1] + slideJ[2] * slideJ[2];
        const double gNew = g - 0.5 * decrement;
        const bool model = definite & (decrement <= modelTolerance * size) & (gNew > 0.0) &
                           (slide2 <= kModelSlide * size * kModelSlide * size);
        const bool settled = apart | flat | converged;
        L.outcome[k] = L.outer[k] < 0.0 ? SupportLanes::kBoundApart
                       : settled        ? SupportLanes::kSettled
                       : model          ? SupportLanes::kModelStep
                                        : SupportLanes::kGoOn;
        const double invU =
            1.0 / std::sqrt(uNew[0] * uNew[0] + uNew[1] * uNew[1] + uNew[2] * uNew[2]);
        for (int e = 0; e < 3; ++e) {
            L.uEnd[e][k] = uNew[e] * invU;
            L.pEnd[0][e][k] = L.p[0][e][k] + slideI[e];
            L.pEnd[1][e][k] = L.p[1][e][k] - slideJ[e];
        }
        L.gEnd[k] = gNew;
    }
}

DEM_ALWAYS_INLINE void evaluateBody(SupportLanes& L, std::size_t n) {
    if (L.start) startLanes(L, n);
    tangentLanes(L, n);
    double hi[W], hj[W], c11[W], c12[W], c22[W], oi[W], oj[W];
    bodyLanes<0>(L, n, hi, L.hi[0], L.hi[1], L.hi[2], oi);
    bodyLanes<1>(L, n, hj, c11, c12, c22, oj);
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        L.h[0][k] = L.hi[0][k] + c11[k];
        L.h[1][k] = L.hi[1][k] + c12[k];
        L.h[2][k] = L.hi[2][k] + c22[k];
        const double du = L.d[0][k] * L.u[0][k] + L.d[1][k] * L.u[1][k] + L.d[2][k] * L.u[2][k];
        L.g[k] = hi[k] + hj[k] - du;
        L.outer[k] = oi[k] + oj[k] - du;
    }
    firstStepLanes(L, n);
}

/// Each lane's support point along its direction, back in the world frame.
DEM_ALWAYS_INLINE void pointLanes(SupportPointLanes& L, std::size_t n) {
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double dir[3] = {L.d[0][k], L.d[1][k], L.d[2][k]};
        double R[9];
        for (int r = 0; r < 9; ++r)
            R[r] = L.R[r][k];
        double db[3];
        for (int a = 0; a < 3; ++a)
            db[a] = R[a] * dir[0] + R[3 + a] * dir[1] + R[6 + a] * dir[2];
        const double A[3] = {L.ax[0][k], L.ax[1][k], L.ax[2][k]};
        double h, pb[3], D[3], kh;
        oneExponentLane(A, L.n[k], db, h, pb, D, kh);
        L.h[k] = h;
        for (int r = 0; r < 3; ++r)
            L.p[r][k] = R[3 * r] * pb[0] + R[3 * r + 1] * pb[1] + R[3 * r + 2] * pb[2];
    }
}

void evaluateGeneric(SupportLanes& L, std::size_t n) {
    evaluateBody(L, n);
}

void pointsGeneric(SupportPointLanes& L, std::size_t n) {
    pointLanes(L, n);
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void evaluateAvx2(SupportLanes& L, std::size_t n) {
    evaluateBody(L, n);
}

__attribute__((target("avx512f,avx512vl,avx512dq"))) void evaluateAvx512(SupportLanes& L,
                                                                         std::size_t n) {
    evaluateBody(L, n);
}

__attribute__((target("avx2"))) void pointsAvx2(SupportPointLanes& L, std::size_t n) {
    pointLanes(L, n);
}

__attribute__((target("avx512f,avx512vl,avx512dq"))) void pointsAvx512(SupportPointLanes& L,
                                                                       std::size_t n) {
    pointLanes(L, n);
}

#endif

/// Copies lane 0's inputs into lane k.
void copyInputs(SupportLanes& L, std::size_t k) {
    for (int a = 0; a < 3; ++a)
        L.u[a][k] = L.u[a][0], L.d[a][k] = L.d[a][0];
    L.size[k] = L.size[0];
    for (SupportLanes::Body& b : L.body) {
        for (int r = 0; r < 9; ++r)
            b.R[r][k] = b.R[r][0];
        for (int a = 0; a < 3; ++a)
            b.ax[a][k] = b.ax[a][0];
        b.n[k] = b.n[0];
        b.sphere[k] = b.sphere[0];
        b.bound[k] = b.bound[0];
    }
}

/// How many lanes a batch of n runs: whole vectors only, so that even one evaluation runs
/// vector code, not the slow scalar remainder. Up to 4 lanes take AVX2 (AVX-512's loop leaves
/// such a remainder to scalar code), more take 8-lane vectors.
std::size_t paddedLanes(std::size_t n) {
    return n <= 4 ? 4 : std::min(W, (n + 7) & ~std::size_t(7));
}

} // namespace

void evaluateSupportPoints(SupportPointLanes& L, std::size_t n) {
    const std::size_t m = paddedLanes(n);
    for (std::size_t k = n; k < m; ++k) { // padded with copies of lane 0
        for (int r = 0; r < 9; ++r)
            L.R[r][k] = L.R[r][0];
        for (int a = 0; a < 3; ++a)
            L.ax[a][k] = L.ax[a][0], L.d[a][k] = L.d[a][0];
        L.n[k] = L.n[0];
    }
#if defined(__x86_64__) && defined(__GNUC__)
    switch (batchIsa()) {
    case BatchIsa::avx512:
        return m == 4 ? pointsAvx2(L, m) : pointsAvx512(L, m);
    case BatchIsa::avx2:
        return pointsAvx2(L, m);
    default:
        break;
    }
#endif
    pointsGeneric(L, m);
}

void evaluateSupportLanes(SupportLanes& L, std::size_t n) {
    // a short batch is padded with copies of its first lane (paddedLanes)
    const std::size_t m = paddedLanes(n);
    for (std::size_t k = n; k < m; ++k)
        copyInputs(L, k);
#if defined(__x86_64__) && defined(__GNUC__)
    switch (batchIsa()) {
    case BatchIsa::avx512:
        return m == 4 ? evaluateAvx2(L, m) : evaluateAvx512(L, m);
    case BatchIsa::avx2:
        return evaluateAvx2(L, m);
    default:
        break;
    }
#endif
    evaluateGeneric(L, m);
}

} // namespace dem
