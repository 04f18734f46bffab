// An inlet: particles created at a steady mass or number rate inside a region (a thin box at a
// chute's head is a face inlet), with a size and shape distribution and an initial velocity,
// never overlapping what is there.
//
// The rate is kept on the books, not per step: by time t the inlet has delivered the particles
// (or mass) due by t, to within one particle, whatever the step. A particle that finds no free
// place (a region filling up) is tried again the next step, so a blocked inlet catches up when
// space appears; the run's log reports the delivered against the requested amount.
#pragma once

#include "creation/ParticleCreation.hpp"
#include "sim/ParticleExchange.hpp"

#include <limits>

namespace dem {

struct InletSpec {
    Region region = Region::box(Vec3::Zero(), Vec3::Ones());
    int material = 0;
    double density = 1.0;
    SizeDistribution sizes = SizeDistribution::fixed(1.0);
    ShapeDistribution shapes;
    double massRate = 0.0;   ///< kg/s (used when > 0)
    double numberRate = 0.0; ///< particles/s (used when massRate is 0)
    Vec3 velocity = Vec3::Zero();
    double start = 0.0;
    double end = std::numeric_limits<double>::infinity();
    int attempts = 50; ///< random places tried per particle per step
};

class Inlet final : public ParticleExchange {
  public:
    Inlet(std::string name, InletSpec spec);
    bool apply(Simulation& sim) override;
    void save(std::map<std::string, double>& extras) const override;
    void load(const std::map<std::string, double>& extras) override;
    std::string summary(const Simulation& sim) const override;

    /// What should have been delivered by time t (kg, or particles for a number rate).
    double due(double t) const;
    double deliveredMass() const { return mass_; }
    double deliveredCount() const { return count_; }
    const InletSpec& spec() const { return spec_; }

  private:
    InletSpec spec_;
    double mass_ = 0.0, count_ = 0.0; ///< delivered so far
    double blockedSteps_ = 0.0;       ///< steps that ended with particles still due
};

} // namespace dem
