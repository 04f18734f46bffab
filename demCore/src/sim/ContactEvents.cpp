// The contact events of a step (sim/ContactEvents.hpp): the records the contact loops kept,
// turned into events with the step's end velocities, handed to every observer, and fed to the
// collision tracker for those that follow collisions.
#include "sim/Simulation.hpp"

#include <algorithm>

namespace dem {

void Simulation::addObserver(ContactObserver* o) {
    if (o && std::find(observers_.begin(), observers_.end(), o) == observers_.end())
        observers_.push_back(o);
}

void Simulation::removeObserver(ContactObserver* o) {
    observers_.erase(std::remove(observers_.begin(), observers_.end(), o), observers_.end());
}

void Simulation::publishContacts() {
    const ParticleStore& p = particles;
    events_.clear();
    for (const ThreadLocal& tl : threadLocal_)
        for (std::size_t k = 0; k < tl.counter.records.size(); ++k) {
            const ContactRecord& r = tl.counter.records[k];
            const ContactRecordGeometry& rg = tl.counter.geometry[k];
            ContactEvent e;
            e.i = r.i;
            e.idI = p.id[r.i];
            e.materialI = p.type[r.i];
            e.point = p.x[r.i] + r.armI;
            e.normal = rg.normal;
            e.overlap = rg.overlap;
            e.force = r.force;
            e.rollingTorque = r.rollingTorque;
            e.normalDamping = r.normalDamping;
            e.tangentialDamping = r.tangentialDamping;
            e.friction = r.friction;
            e.slip = rg.slip;
            if (r.j >= 0) {
                const auto j = static_cast<std::size_t>(r.j);
                e.j = r.j;
                e.idJ = p.id[j];
                e.materialJ = p.type[j];
                e.effectiveMass = p.mass[r.i] * p.mass[j] / (p.mass[r.i] + p.mass[j]);
            } else {
                e.effectiveMass = p.mass[r.i];
                e.wall = -1 - r.j;
                e.facet = rg.facet;
                e.materialJ = walls[static_cast<std::size_t>(e.wall)]->material();
            }
            // the relative motion as the energy books take it
            const RelativeMotion m = relativeMotion(r);
            e.velocity = m.velocity;
            e.angularVelocity = m.spin;
            events_.push_back(e);
        }
    bool collisions = false;
    for (ContactObserver* o : observers_) {
        o->contacts(*this, events_);
        collisions = collisions || o->wantsCollisions();
    }
    if (!collisions) return;
    ended_.clear();
    collisions_.add(events_, particles, time_, dt, step_, ended_);
    if (ended_.empty()) return;
    for (ContactObserver* o : observers_)
        if (o->wantsCollisions()) o->collisionsEnded(*this, ended_);
}

void Simulation::closeCollisions() {
    ended_.clear();
    collisions_.closeAll(ended_);
    if (ended_.empty()) return;
    for (ContactObserver* o : observers_)
        if (o->wantsCollisions()) o->collisionsEnded(*this, ended_);
}

} // namespace dem
