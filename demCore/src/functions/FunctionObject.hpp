// Analysis objects named in the case's `functions` block, OpenFOAM style: each writes its own
// time series to postProcessing/<name>/<startTime>/<file>.dat (whitespace columns, '#' header).
// One that needs every contact of a step is also a ContactObserver (sim/ContactEvents.hpp) and
// returns itself from contactObserver(): the run registers it with the engine. A new one is one
// new file plus one row in FunctionObjectTable.cpp.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dem {

class ContactObserver;
class Dict;
class ParticleExchange;
class Simulation;

class FunctionObject {
  public:
    FunctionObject(std::string name, const Dict& d);
    virtual ~FunctionObject() = default;
    const std::string& name() const { return name_; }

    /// Opens outputs under caseDir/postProcessing/<name>/<timeName(startTime)>/.
    virtual void start(const Simulation& sim, const std::filesystem::path& caseDir) = 0;
    /// Called after every step; acts when its interval has passed. A record that could not be
    /// written (a .dat stream's flush failed: a full disk) throws WriteError naming the function,
    /// its directory and the system's reason.
    void maybeExecute(const Simulation& sim, bool force = false);
    /// The bytes of each record file it writes (a wall's or a grid's fields as HDF5), known
    /// once started; 0 for a function whose records are rows of a .dat file. For the banner's
    /// estimate of the outputs to come.
    virtual double bytesPerRecord() const { return 0.0; }
    /// Simulated seconds between records (0: every step).
    double interval() const { return interval_; }
    /// A restarted run: the records go on every interval from the restart time t, as they
    /// would have in a run never stopped (no record at t itself: the stopped run wrote it).
    void resumeAt(double t) { lastTime_ = t; }
    /// At the run's end: the last record and any summary files (the default: a record now).
    virtual void end(const Simulation& sim) { maybeExecute(sim, true); }
    /// end(), its records checked as maybeExecute's are (the driver calls this).
    void finish(const Simulation& sim);
    /// Called after every step, after maybeExecute, for a function that changes the case as it
    /// runs (wear moves a mesh wall's surface); the others do nothing.
    virtual void adjust(Simulation& /*sim*/) {}
    /// For a function whose state a restart must carry (wear's moved surface): saveState writes
    /// it beside each restart file, loadState reads it back when a run restarts from that file
    /// (after start()).
    virtual bool hasState() const { return false; }
    virtual void saveState(const std::filesystem::path& /*file*/) const {}
    virtual void loadState(const std::filesystem::path& /*file*/, Simulation& /*sim*/) {}
    /// Itself, for a function that watches the contacts (the run registers it with the engine
    /// before the first step); nullptr for the others.
    virtual ContactObserver* contactObserver() { return nullptr; }
    /// True for a function that reads the energy books (Simulation::energy): the engine keeps
    /// them only then (a second pass over the contacts).
    virtual bool needsEnergyBooks() const { return false; }

  protected:
    /// Called after every step before the interval test (for running sums; default nothing).
    virtual void everyStep(const Simulation& /*sim*/) {}
    virtual void execute(const Simulation& sim) = 0;
    /// The index of the wall called `wall`; a CaseError naming this function if there is none.
    std::size_t wallNamed(const Simulation& sim, const std::string& wall) const;
    /// The triangle-mesh walls named (all of them for an empty list), by index; a CaseError
    /// naming this function, the wall and the analysis `what` if one is another kind or if
    /// none is a mesh.
    std::vector<std::size_t> meshWallsNamed(const Simulation& sim,
                                            const std::vector<std::string>& names,
                                            const std::string& what) const;
    /// The inlet or outlet called `exchange`; a CaseError naming this function if there is none.
    const ParticleExchange& exchangeNamed(const Simulation& sim, const std::string& exchange) const;
    /// The index of the material called `material`; a CaseError naming this function if none.
    int materialNamed(const Simulation& sim, const std::string& material) const;
    /// caseDir/postProcessing/<name>/<timeName(startTime)>/, created.
    std::filesystem::path outputDir(const std::filesystem::path& caseDir, double startTime) const;
    /// Opens a .dat file (truncating) with a '#' header line of column names. Its stream throws
    /// on a failed write (badbit), which maybeExecute and finish turn into a WriteError: every
    /// function flushes after its rows, so a full disk is met at the record that did not fit.
    std::ofstream openDat(const std::filesystem::path& caseDir, double startTime,
                          const std::string& file, const std::vector<std::string>& columns);

    std::string name_;
    double interval_ = 0.0; ///< simulated seconds between records (0: every step)
    double lastTime_ = -1e300;

  private:
    /// `what` with a failed record's WriteError (the directory of the last .dat opened)
    template <class F> void checkingRecords(F&& what);
    std::filesystem::path datDir_;
};

} // namespace dem
