// Things that add particles to a running simulation or take them out: inlets and outlets.
// Each acts once per step, after the drift and before the forces (Simulation::step), so forces
// are always those of the particles present; a change forces a neighbour-list rebuild. The
// energy books follow: what enters or leaves carries its kinetic and potential energy
// (EnergyTally::inserted, removed), so the balance still closes.
//
// Each also lists the particles its last step added or removed (exchanged()): flow rates,
// residence times and partition curves are read from these lists, with no edit of the engine.
#pragma once

#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace dem {

class Simulation;

/// A particle an inlet added or an outlet removed, as it was at that moment.
struct ExchangedParticle {
    ParticleId id = 0;
    int material = 0;
    double diameter = 0.0; ///< of the sphere of equal volume, m
    double mass = 0.0;     ///< kg
    Vec3 x, v;
    static ExchangedParticle of(const ParticleStore& p, std::size_t k) {
        return {p.id[k], p.type[k], 2.0 * p.equivalentRadius(k), p.mass[k], p.x[k], p.v[k]};
    }
};

class ParticleExchange {
  public:
    explicit ParticleExchange(std::string name) : name_(std::move(name)) {}
    virtual ~ParticleExchange() = default;
    const std::string& name() const { return name_; }

    /// Opens its outputs under caseDir/postProcessing/<name>/<timeName(time)>/ (if any).
    virtual void start(const Simulation& /*sim*/, const std::filesystem::path& /*caseDir*/) {}
    /// The step's exchange: forgets the last step's list, then apply(). What the engine calls.
    bool exchange(Simulation& sim) {
        exchanged_.clear();
        return apply(sim);
    }
    /// Adds or removes particles now (appending each to exchanged_); true if the set changed.
    virtual bool apply(Simulation& sim) = 0;
    /// What the last exchange() added (an inlet) or removed (an outlet).
    const std::vector<ExchangedParticle>& exchanged() const { return exchanged_; }
    /// Counters a restart must keep, as named numbers (keys are prefixed with the name).
    virtual void save(std::map<std::string, double>& /*extras*/) const {}
    virtual void load(const std::map<std::string, double>& /*extras*/) {}
    /// One line for the end of the run's log.
    virtual std::string summary(const Simulation& sim) const = 0;

  protected:
    std::string name_;
    std::vector<ExchangedParticle> exchanged_;
};

} // namespace dem
