// An outlet: removes every particle whose centre is inside a region, or beyond a plane (on the
// side its normal points to), and records each removal - time, id, volume-equivalent diameter,
// mass, shape, position, velocity - in postProcessing/<name>/<startTime>/removed.dat, so that
// flow rates, size distributions of what left, and residence times (with the ids' creation
// times) can be worked out afterwards.
#pragma once

#include "creation/ParticleCreation.hpp"
#include "sim/ParticleExchange.hpp"

#include <fstream>
#include <memory>

namespace dem {

struct OutletSpec {
    std::shared_ptr<const Region> region; ///< remove inside it (none: beyond the plane), or
    Vec3 planePoint = Vec3::Zero(), planeNormal = Vec3::UnitZ(); ///< beyond this plane
};

class Outlet final : public ParticleExchange {
  public:
    Outlet(std::string name, OutletSpec spec);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    bool apply(Simulation& sim) override;
    void save(std::map<std::string, double>& extras) const override;
    void load(const std::map<std::string, double>& extras) override;
    std::string summary(const Simulation& sim) const override;

    bool removes(const Vec3& x) const;
    double removedMass() const { return mass_; }
    double removedCount() const { return count_; }

  private:
    OutletSpec spec_;
    std::filesystem::path file_;
    std::ofstream out_;
    double mass_ = 0.0, count_ = 0.0;
};

} // namespace dem
