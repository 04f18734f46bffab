// postProcessing/<name>/<startTime>/<wall>.dat for each wall (or those listed under `walls`): the
// force and torque the particles put on it, the torque about its rotation axis, and the power
// its motion delivers to the particles - what a mill's drive draws (net power, as plants report
// it), or a vibrating screen's exciter.
//
//   P = -(F_wall . d'(t) + T_wall . omega)        (F_wall, T_wall: on the wall, T about its centre)
//
// The power is integrated every step (work, J), so the `meanPower` column is the exact mean over
// the interval since the last line, however sparse the lines; `power` is the value at the line's
// step.
#pragma once

#include "functions/FunctionObject.hpp"

#include <vector>

namespace dem {

class WallForcesFunction final : public FunctionObject {
  public:
    WallForcesFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;

    /// The power wall w's motion delivers to the particles now, W.
    static double wallPower(const Simulation& sim, std::size_t w);

  protected:
    void everyStep(const Simulation& sim) override;
    void execute(const Simulation& sim) override;

  private:
    std::vector<std::string> names_; ///< asked for (empty: all)
    std::vector<std::size_t> walls_; ///< their indices
    std::vector<std::ofstream> out_;
    std::vector<double> work_, workAtLine_;
    double timeAtLine_ = 0.0;
};

} // namespace dem
