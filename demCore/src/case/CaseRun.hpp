// A case's run, step by step: what demRun does in one call (runCase), opened up for drivers
// that advance the DEM in pieces, such as the OpenFOAM coupling (N DEM steps per fluid step).
// start() restarts or starts fresh and writes the first outputs; advanceTo(t) steps, writing
// snapshots, restarts, function objects and log lines as they fall due; finish() writes the
// last of them and the summary. Stopping on SIGINT/SIGTERM writes a restart first.
#pragma once

#include "case/Case.hpp"
#include "output/Restart.hpp"
#include "output/SnapshotWriter.hpp"

#include <chrono>
#include <cstdint>
#include <ostream>

namespace dem {

class CaseRun {
  public:
    CaseRun(Case& c, const RunOptions& opt);
    void start();
    /// Steps until the simulation time is within half a step of t. False if a stop signal
    /// ended it (a restart and the outputs are written; stoppedBy() says which signal).
    bool advanceTo(double t);
    /// The end-of-run outputs, restart and summary; returns 0.
    int finish();
    int stoppedBy() const { return stoppedBy_; }
    void saveRestart();

  private:
    /// advanceTo's steps (advanceTo adds what is intact to a failed record's write)
    bool advanceSteps(double t);
    /// Writes the step's snapshot; a failed write (a full disk) stops the run saying what of
    /// its outputs is intact.
    void writeSnapshot();
    /// The end of a failed write's message: the last complete restart and snapshot.
    std::string whatIsIntact() const;
    /// Says how much the snapshots still to come will take (at the size of the last one) and
    /// warns when that is more than the case's disk has free.
    void sayOutputVolume() const;
    /// restart/state_<name>_<step>.txt: a function's state beside the restart of that step
    std::filesystem::path functionStatePath(const std::string& name, std::uint64_t step) const;

    Case& c;
    Simulation& sim;
    RunControl& rc;
    RunOptions opt;
    std::ostream& log;
    SnapshotWriter snaps;
    RestartExtras extras;
    double overlapSum = 0.0, overlapSteps = 0.0, overlapMax = 0.0;
    /// narrow-phase counts of pairs with a non-sphere, over the whole run (restarts included)
    double shapeCount[5] = {0, 0, 0, 0, 0};
    double eps = 0.0, nextSnap = 0.0, nextRestart = 0.0, nextLog = 0.0, t0 = 0.0;
    std::chrono::steady_clock::time_point wall0, lastTerm;
    std::uint64_t step0 = 0;
    int stoppedBy_ = 0;
};

} // namespace dem
