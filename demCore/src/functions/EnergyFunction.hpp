// The energy budget (function object `energy`), docs/models/energy.md.
#pragma once

#include "functions/FunctionObject.hpp"

#include <fstream>

namespace dem {

/// postProcessing/energy: kinetic (translational, rotational), potential, elastic energy,
/// cumulative dissipation by normal damping, tangential damping, friction and rolling, work of
/// moving walls, their balance, contact count and overlaps (% of diameter).
class EnergyFunction final : public FunctionObject {
  public:
    EnergyFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    bool needsEnergyBooks() const override { return true; }

  protected:
    void execute(const Simulation& sim) override;

  private:
    std::ofstream out_;
};

} // namespace dem
