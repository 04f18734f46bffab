// Analysis objects named in the case's `functions` block, OpenFOAM style: each writes its own
// time series to postProcessing/<name>/<startTime>/<file>.dat (whitespace columns, '#' header).
// A new one is one new file plus a line in functionObjectTable() (FunctionObject.cpp).
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dem {

class Dict;
class Simulation;

class FunctionObject {
  public:
    FunctionObject(std::string name, const Dict& d);
    virtual ~FunctionObject() = default;
    const std::string& name() const { return name_; }

    /// Opens outputs under caseDir/postProcessing/<name>/<timeName(startTime)>/.
    virtual void start(const Simulation& sim, const std::filesystem::path& caseDir) = 0;
    /// Called after every step; acts when its interval has passed.
    void maybeExecute(const Simulation& sim, bool force = false);
    virtual void end(const Simulation& sim) { maybeExecute(sim, true); }
    /// True for functions that read Simulation::wallSamples() (the driver then collects them).
    virtual bool needsWallSamples() const { return false; }

  protected:
    /// Called after every step before the interval test (for running sums; default nothing).
    virtual void everyStep(const Simulation& /*sim*/) {}
    virtual void execute(const Simulation& sim) = 0;
    /// The index of the wall called `wall`; a CaseError naming this function if there is none.
    std::size_t wallNamed(const Simulation& sim, const std::string& wall) const;
    /// Opens a .dat file (truncating) with a '#' header line of column names.
    std::ofstream openDat(const std::filesystem::path& caseDir, double startTime,
                          const std::string& file, const std::vector<std::string>& columns);

    std::string name_;
    double interval_ = 0.0; ///< simulated seconds between records (0: every step)
    double lastTime_ = -1e300;
};

using FunctionObjectFactory =
    std::function<std::unique_ptr<FunctionObject>(const std::string& name, const Dict& d)>;
const std::vector<std::pair<std::string, FunctionObjectFactory>>& functionObjectTable();
/// Builds the function object named by the block's 'type' key.
std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& name, const Dict& d);

/// postProcessing/energy: kinetic (translational, rotational), potential, elastic energy,
/// cumulative dissipation by normal damping, tangential damping, friction and rolling, work of
/// moving walls, their balance, contact count and overlaps (% of diameter).
class EnergyFunction final : public FunctionObject {
  public:
    EnergyFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;

  protected:
    void execute(const Simulation& sim) override;

  private:
    std::ofstream out_;
};

} // namespace dem
