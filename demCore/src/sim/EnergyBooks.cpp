// The energy books (Simulation::bookEnergy, energy()): the work of every dissipative force part
// over the step, with the step's synchronised velocities, so that the budget closes.
#include "sim/Simulation.hpp"

#include <omp.h>

namespace dem {

void Simulation::bookRecords(const std::vector<ContactRecord>& records, EnergyTally& t) const {
    for (const ContactRecord& r : records) {
        const RelativeMotion m = relativeMotion(r);
        const Vec3& vRel = m.velocity;
        const Vec3& wRel = m.spin;
        if (r.j < 0)
            t.wallWork += dt * (r.force.dot(m.wallVelocity) + r.rollingTorque.dot(m.wallSpin));
        t.normalDamping -= dt * r.normalDamping.dot(vRel);
        t.tangentialDamping -= dt * r.tangentialDamping.dot(vRel);
        t.friction -= dt * r.friction.dot(vRel);
        t.rolling -= dt * r.rollingTorque.dot(wRel);
    }
}

void Simulation::bookEnergy() {
    // Work of each force part over the step, with the synchronised velocities v(n): with
    // velocity Verlet, sum_n dt F(n).v(n) equals the kinetic energy change exactly (up to
    // terms that vanish when no contact is active at the ends), so the budget closes.
    // Each thread books the pair contacts it evaluated; partial sums are added in thread order.
    const int nThreads = static_cast<int>(threadLocal_.size());
    std::vector<EnergyTally> partial(nThreads);
#pragma omp parallel for schedule(static, 1) num_threads(nThreads)
    for (int t = 0; t < nThreads; ++t)
        bookRecords(threadLocal_[t].counter.records, partial[t]);
    for (const EnergyTally& e : partial) {
        tally_.normalDamping += e.normalDamping;
        tally_.tangentialDamping += e.tangentialDamping;
        tally_.friction += e.friction;
        tally_.rolling += e.rolling;
        tally_.wallWork += e.wallWork;
    }
}

double Simulation::rotationalEnergy(std::size_t i) const {
    const ParticleStore& p = particles;
    if (p.isSphere(i)) return 0.5 / p.invInertia[i] * p.omega[i].squaredNorm();
    const Vec3 wb = p.q[i].conjugate() * p.omega[i];
    return 0.5 * wb.dot(p.principalInertia(i).cwiseProduct(wb));
}

double Simulation::mechanicalEnergy(std::size_t i) const {
    const ParticleStore& p = particles;
    return 0.5 * p.mass[i] * p.v[i].squaredNorm() + rotationalEnergy(i) -
           p.mass[i] * gravity.dot(p.x[i]);
}

EnergyBudget Simulation::energy() const {
    EnergyBudget b{0, 0, 0, stats_.elasticEnergy, tally_};
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.nOwned(); ++i) {
        b.translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        b.rotational += rotationalEnergy(i);
        b.potential -= p.mass[i] * gravity.dot(p.x[i]);
    }
    return b;
}

} // namespace dem
