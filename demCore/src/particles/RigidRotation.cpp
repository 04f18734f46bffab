#include "particles/RigidRotation.hpp"

#include "particles/BodyAxisTurn.hpp"

#include <cmath>

namespace dem {

namespace {

/// sin and cos of x: the series where the turn is small (always, in a DEM step), else the
/// library's.
void sinCos(double x, double& s, double& c) {
    if (std::abs(x) < 0.1)
        sinCosSmall(x, s, c);
    else
        s = std::sin(x), c = std::cos(x);
}

void freeRotationInv(Quat& q, Vec3& Lb, const Vec3& invI, double dt) {
    double qa[4] = {q.w(), q.x(), q.y(), q.z()};
    double L[3] = {Lb.x(), Lb.y(), Lb.z()};
    const double inv[3] = {invI.x(), invI.y(), invI.z()};
    turnFreely(qa, L, inv, dt, sinCos);
    q = Quat(qa[0], qa[1], qa[2], qa[3]);
    q.normalize();
    Lb = Vec3(L[0], L[1], L[2]);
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
