#include "particles/ParticleStore.hpp"

#include <algorithm>

namespace dem {

std::size_t ParticleStore::addSphere(ParticleId pid, int materialType, double r, double density,
                                     const Vec3& pos, const Vec3& vel, const Vec3& angVel) {
    const double m = sphereMass(r, density);
    id.push_back(pid);
    type.push_back(materialType);
    radius.push_back(r);
    mass.push_back(m);
    invMass.push_back(1.0 / m);
    invInertia.push_back(1.0 / sphereInertia(m, r));
    x.push_back(pos);
    v.push_back(vel);
    omega.push_back(angVel);
    q.push_back(Quat::Identity());
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    nextId_ = std::max(nextId_, pid + 1);
    return nOwned_++;
}

void ParticleStore::resizeOwned(std::size_t n) {
    id.resize(n);
    type.resize(n);
    radius.resize(n);
    mass.resize(n);
    invMass.resize(n);
    invInertia.resize(n);
    x.resize(n);
    v.resize(n);
    omega.resize(n);
    q.resize(n, Quat::Identity());
    force.resize(n);
    torque.resize(n);
    nOwned_ = n;
    for (const ParticleId i : id)
        nextId_ = std::max(nextId_, i + 1);
}

namespace {
template <class T> void swapLast(std::vector<T>& a, std::size_t i) {
    a[i] = a.back();
    a.pop_back();
}
template <class T> void permute(std::vector<T>& a, const std::vector<std::size_t>& order) {
    std::vector<T> tmp(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        tmp[k] = a[order[k]];
    a.swap(tmp);
}
} // namespace

void ParticleStore::removeSwap(std::size_t i) {
    swapLast(id, i);
    swapLast(type, i);
    swapLast(radius, i);
    swapLast(mass, i);
    swapLast(invMass, i);
    swapLast(invInertia, i);
    swapLast(x, i);
    swapLast(v, i);
    swapLast(omega, i);
    swapLast(q, i);
    swapLast(force, i);
    swapLast(torque, i);
    --nOwned_;
}

void ParticleStore::reorder(const std::vector<std::size_t>& order) {
    permute(id, order);
    permute(type, order);
    permute(radius, order);
    permute(mass, order);
    permute(invMass, order);
    permute(invInertia, order);
    permute(x, order);
    permute(v, order);
    permute(omega, order);
    permute(q, order);
    permute(force, order);
    permute(torque, order);
}

void ParticleStore::reserve(std::size_t n) {
    id.reserve(n);
    type.reserve(n);
    radius.reserve(n);
    mass.reserve(n);
    invMass.reserve(n);
    invInertia.reserve(n);
    x.reserve(n);
    v.reserve(n);
    omega.reserve(n);
    q.reserve(n);
    force.reserve(n);
    torque.reserve(n);
}

void ParticleStore::clear() {
    *this = ParticleStore{};
}

} // namespace dem
