// Things that add particles to a running simulation or take them out: inlets and outlets.
// Each acts once per step, after the drift and before the forces (Simulation::step), so forces
// are always those of the particles present; a change forces a neighbour-list rebuild. The
// energy books follow: what enters or leaves carries its kinetic and potential energy
// (EnergyTally::inserted, removed), so the balance still closes.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace dem {

class Simulation;

class ParticleExchange {
  public:
    explicit ParticleExchange(std::string name) : name_(std::move(name)) {}
    virtual ~ParticleExchange() = default;
    const std::string& name() const { return name_; }

    /// Opens its outputs under caseDir/postProcessing/<name>/<timeName(time)>/ (if any).
    virtual void start(const Simulation& /*sim*/, const std::filesystem::path& /*caseDir*/) {}
    /// Adds or removes particles now; true if the particle set changed.
    virtual bool apply(Simulation& sim) = 0;
    /// Counters a restart must keep, as named numbers (keys are prefixed with the name).
    virtual void save(std::map<std::string, double>& /*extras*/) const {}
    virtual void load(const std::map<std::string, double>& /*extras*/) {}
    /// One line for the end of the run's log.
    virtual std::string summary(const Simulation& sim) const = 0;

  protected:
    std::string name_;
};

} // namespace dem
