#include "particles/RotationLanes.hpp"

#include "core/BatchIsa.hpp"
#include "particles/BodyAxisTurn.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

void RotationLanes::set(std::size_t k, const Quat& qk, const Vec3& w, const Vec3& Ik,
                        const Vec3& t) {
    q[0][k] = qk.w(), q[1][k] = qk.x(), q[2][k] = qk.y(), q[3][k] = qk.z();
    for (int a = 0; a < 3; ++a) {
        omega[a][k] = w[a];
        I[a][k] = Ik[a];
        torque[a][k] = t[a];
    }
}

Quat RotationLanes::orientation(std::size_t k) const {
    return Quat(q[0][k], q[1][k], q[2][k], q[3][k]);
}

Vec3 RotationLanes::angularVelocity(std::size_t k) const {
    return Vec3(omega[0][k], omega[1][k], omega[2][k]);
}

namespace {

constexpr std::size_t W = RotationLanes::kLanes;

/// The rotation matrix of the unit quaternion (w, x, y, z), row-major.
DEM_ALWAYS_INLINE void matrixOf(const double q[4], double R[9]) {
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = 1.0 - 2.0 * (y * y + z * z), R[1] = 2.0 * (x * y - w * z), R[2] = 2.0 * (x * z + w * y);
    R[3] = 2.0 * (x * y + w * z), R[4] = 1.0 - 2.0 * (x * x + z * z), R[5] = 2.0 * (y * z - w * x);
    R[6] = 2.0 * (x * z - w * y), R[7] = 2.0 * (y * z + w * x), R[8] = 1.0 - 2.0 * (x * x + y * y);
}

/// omega += h R (invI o (R^T torque)): the world angular momentum R I R^T omega gains h torque.
DEM_ALWAYS_INLINE void kick(const double R[9], double w[3], const double invI[3], const double t[3],
                            double h) {
    double b[3];
    for (int a = 0; a < 3; ++a)
        b[a] = (R[a] * t[0] + R[3 + a] * t[1] + R[6 + a] * t[2]) * invI[a];
    for (int r = 0; r < 3; ++r)
        w[r] += h * (R[3 * r] * b[0] + R[3 * r + 1] * b[1] + R[3 * r + 2] * b[2]);
}

/// The inverse principal moments of lane k, divided here in vector lanes (not one body at a
/// time when the lanes are filled). A moment that is not positive (none is, in a lane in use)
/// gives 1 instead of a division by zero.
DEM_ALWAYS_INLINE void inverseMoments(const RotationLanes& L, std::size_t k, double invI[3]) {
    for (int a = 0; a < 3; ++a)
        invI[a] = 1.0 / (L.I[a][k] > 0.0 ? L.I[a][k] : 1.0);
}

DEM_ALWAYS_INLINE void kickAndTurnBody(RotationLanes& L, std::size_t n, double h, double dt) {
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        double q[4] = {L.q[0][k], L.q[1][k], L.q[2][k], L.q[3][k]};
        double w[3] = {L.omega[0][k], L.omega[1][k], L.omega[2][k]};
        const double I[3] = {L.I[0][k], L.I[1][k], L.I[2][k]};
        double invI[3];
        inverseMoments(L, k, invI);
        const double t[3] = {L.torque[0][k], L.torque[1][k], L.torque[2][k]};
        double R[9];
        matrixOf(q, R);
        kick(R, w, invI, t, h);
        // the body-frame angular momentum, turned through the five parts of the free motion
        double Lb[3];
        for (int a = 0; a < 3; ++a)
            Lb[a] = I[a] * (R[a] * w[0] + R[3 + a] * w[1] + R[6 + a] * w[2]);
        // no turn is faster than |Lb| max(invI) dt / 2 (|Lb| does not change in them)
        const double maxInv = std::max(invI[0], std::max(invI[1], invI[2]));
        const double fastest =
            0.5 * dt * maxInv * std::sqrt(Lb[0] * Lb[0] + Lb[1] * Lb[1] + Lb[2] * Lb[2]);
        L.fast[k] = fastest < 0.1 ? 0.0 : 1.0;
        turnFreely(q, Lb, invI, dt, sinCosSmall);
        const double inv = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (int a = 0; a < 4; ++a)
            q[a] *= inv;
        matrixOf(q, R);
        for (int a = 0; a < 3; ++a)
            Lb[a] *= invI[a];
        for (int r = 0; r < 3; ++r)
            w[r] = R[3 * r] * Lb[0] + R[3 * r + 1] * Lb[1] + R[3 * r + 2] * Lb[2];
        for (int a = 0; a < 4; ++a)
            L.q[a][k] = q[a];
        for (int a = 0; a < 3; ++a)
            L.omega[a][k] = w[a];
    }
}

DEM_ALWAYS_INLINE void kickBody(RotationLanes& L, std::size_t n, double h) {
    // lanes are independent (no alias check)
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k) {
        const double q[4] = {L.q[0][k], L.q[1][k], L.q[2][k], L.q[3][k]};
        double w[3] = {L.omega[0][k], L.omega[1][k], L.omega[2][k]};
        double invI[3];
        inverseMoments(L, k, invI);
        const double t[3] = {L.torque[0][k], L.torque[1][k], L.torque[2][k]};
        double R[9];
        matrixOf(q, R);
        kick(R, w, invI, t, h);
        for (int a = 0; a < 3; ++a)
            L.omega[a][k] = w[a];
    }
}

void kickAndTurnGeneric(RotationLanes& L, std::size_t n, double h, double dt) {
    kickAndTurnBody(L, n, h, dt);
}
void kickGeneric(RotationLanes& L, std::size_t n, double h) {
    kickBody(L, n, h);
}
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void kickAndTurnAvx2(RotationLanes& L, std::size_t n, double h,
                                                     double dt) {
    kickAndTurnBody(L, n, h, dt);
}
__attribute__((target("avx2"))) void kickAvx2(RotationLanes& L, std::size_t n, double h) {
    kickBody(L, n, h);
}
__attribute__((target("avx512f,avx512vl,avx512dq"))) void
kickAndTurnAvx512(RotationLanes& L, std::size_t n, double h, double dt) {
    kickAndTurnBody(L, n, h, dt);
}
__attribute__((target("avx512f,avx512vl,avx512dq"))) void kickAvx512(RotationLanes& L,
                                                                     std::size_t n, double h) {
    kickBody(L, n, h);
}
#endif

} // namespace

void kickAndTurnLanes(RotationLanes& L, std::size_t n, double h, double dt) {
    n = std::min(n, W);
    switch (batchIsa()) {
#if defined(__x86_64__) && defined(__GNUC__)
    case BatchIsa::avx512:
        return kickAndTurnAvx512(L, n, h, dt);
    case BatchIsa::avx2:
        return kickAndTurnAvx2(L, n, h, dt);
#endif
    default:
        return kickAndTurnGeneric(L, n, h, dt);
    }
}

void kickLanes(RotationLanes& L, std::size_t n, double h) {
    n = std::min(n, W);
    switch (batchIsa()) {
#if defined(__x86_64__) && defined(__GNUC__)
    case BatchIsa::avx512:
        return kickAvx512(L, n, h);
    case BatchIsa::avx2:
        return kickAvx2(L, n, h);
#endif
    default:
        return kickGeneric(L, n, h);
    }
}

} // namespace dem
