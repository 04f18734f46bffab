// postProcessing/<name>/<startTime>/particle_<id>.dat for each particle id listed: the
// trajectory of chosen grains (a settling sphere, a tracer in a mixer): time x y z vx vy vz
// wx wy wz. A particle that has left (an outlet) stops its file.
#pragma once

#include "core/Types.hpp"
#include "functions/FunctionObject.hpp"

#include <vector>

namespace dem {

class TrackParticlesFunction final : public FunctionObject {
  public:
    TrackParticlesFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;

  protected:
    void execute(const Simulation& sim) override;

  private:
    std::vector<ParticleId> ids_;
    std::vector<std::ofstream> out_;
};

} // namespace dem
