#include "particles/RigidRotation.hpp"

#include <cmath>

namespace dem {

namespace {

/// sin and cos of x. Per-step turns are tiny (|x| << 0.1), where a short series is exact to
/// round-off and much cheaper than the library's sincos; larger angles go to the library.
void sinCos(double x, double& s, double& c) {
    if (std::abs(x) < 0.1) {
        // Taylor series to x^9 and x^10: what is left is below 1e-17 relative for |x| < 0.1
        const double x2 = x * x;
        s = x *
            (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)))));
        c = 1.0 + x2 * (-0.5 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 +
                                                      x2 * (1.0 / 40320 - x2 * (1.0 / 3628800)))));
    } else {
        s = std::sin(x), c = std::cos(x);
    }
}

/// Exact flow of the part L_k^2 / 2 I_k over h: the body turns about its own axis k at rate
/// L_k / I_k; seen from the body, the other two components of L turn the opposite way.
/// (k is a template argument so that the quaternion product with the turn, which has one
/// non-zero axis component, compiles to its few non-zero terms.)
template <int k> void turnAboutBodyAxis(Quat& q, Vec3& Lb, const Vec3& invI, double h) {
    constexpr int u = (k + 1) % 3, v = (k + 2) % 3;
    double sh, ch; // of the half angle, which the quaternion needs; the full one follows
    sinCos(0.5 * h * Lb[k] * invI[k], sh, ch);
    const double c = 1.0 - 2.0 * sh * sh, s = 2.0 * sh * ch;
    const double lu = Lb[u], lv = Lb[v];
    Lb[u] = c * lu + s * lv;
    Lb[v] = -s * lu + c * lv;
    // q * (ch, sh e_k) = (w ch - sh q_k, ch q_vec + sh (w e_k + q_vec x e_k))
    const double w = q.w();
    const Vec3 qv = q.vec();
    Quat r;
    r.w() = w * ch - sh * qv[k];
    r.vec()[k] = ch * qv[k] + sh * w;
    r.vec()[u] = ch * qv[u] + sh * qv[v]; // (q_vec x e_k)_u = q_v
    r.vec()[v] = ch * qv[v] - sh * qv[u]; // (q_vec x e_k)_v = -q_u
    q = r;
}

void freeRotationInv(Quat& q, Vec3& Lb, const Vec3& invI, double dt) {
    const double h = 0.5 * dt;
    turnAboutBodyAxis<2>(q, Lb, invI, h);
    turnAboutBodyAxis<1>(q, Lb, invI, h);
    turnAboutBodyAxis<0>(q, Lb, invI, dt);
    turnAboutBodyAxis<1>(q, Lb, invI, h);
    turnAboutBodyAxis<2>(q, Lb, invI, h);
    q.normalize();
}

} // namespace

void freeRotation(Quat& q, Vec3& Lb, const Vec3& I, double dt) {
    freeRotationInv(q, Lb, I.cwiseInverse(), dt);
}

void kickAngularMomentum(const Quat& q, Vec3& omega, const Vec3& I, const Vec3& torque, double h) {
    const Vec3 L = angularMomentum(q, omega, I) + h * torque;
    omega = q * Vec3((q.conjugate() * L).cwiseQuotient(I));
}

void freeRotationOmega(Quat& q, Vec3& omega, const Vec3& I, double dt) {
    const Vec3 invI = I.cwiseInverse();
    Vec3 Lb = I.cwiseProduct(q.conjugate() * omega);
    freeRotationInv(q, Lb, invI, dt);
    omega = q * Vec3(Lb.cwiseProduct(invI));
}

void rotateRigidBody(Quat& q, Vec3& omega, const Vec3& I, const Vec3& torque, double dt) {
    kickAngularMomentum(q, omega, I, torque, 0.5 * dt);
    freeRotationOmega(q, omega, I, dt);
    kickAngularMomentum(q, omega, I, torque, 0.5 * dt);
}

} // namespace dem
