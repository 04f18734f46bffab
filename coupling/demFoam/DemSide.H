// The DEM's side of a coupled solver's run, shared by demFoam and demInterFoam: dem.yaml loaded
// from the (undecomposed) case, its run started (fresh or from the restart at the fluid's start
// time), advanced to each fluid time, and stopped with the fluid on a signal. On every rank
// the same DEM runs, on one thread each in parallel runs (then the DEMs are identical); rank 0
// writes the outputs, the others in their processor directories.
#pragma once

#include "case/CaseRun.hpp"

#include "fvCFD.H"

#include <chrono>
#include <memory>

namespace demfoam {

/// Wall seconds spent in each part of a coupled run, said at the end: where a run's time goes
/// is the first question when it is slow.
struct PhaseTimes {
    using clock = std::chrono::steady_clock;
    clock::time_point mark = clock::now();
    double fluid = 0, dem = 0, map = 0, loads = 0, start = 0;
    /// the seconds since the last call, added to `to`
    void add(double& to);
    void report(Foam::Ostream& os) const;
};

/// Before the solver makes its Time: a run that continues from its latest time (startFrom
/// latestTime) and whose newest time directory has no DEM restart was stopped while writing
/// that time (a kill, a crash, a lost machine: the DEM writes its restart after the fluid's
/// fields, so a time with one is complete). Such times are moved aside, as <time>.unfinished
/// (in each processor* of a parallel run; not a time name, so OpenFOAM skips it, and nothing is
/// deleted), and the run continues from the newest time complete on every rank, saying so.
/// Nothing changes otherwise; an explicit startTime without a DEM restart stays an error.
void setAsideUnfinishedTimes(const Foam::argList& args);

/// For tests of the above: with DEMFOAM_TEST_KILL_BEFORE_RESTART=t in the environment, the
/// process kills itself (SIGKILL, as kill -9 does) after writing the fluid's fields of the
/// first write time >= t, before the DEM's restart there.
void killBeforeRestartIfAsked(const Foam::Time& runTime);

class DemSide {
  public:
    /// Loads dem.yaml (a fatal error names the file and key on bad input) and checks it
    /// against the fluid: its time step fits in the fluid's, no `liquid` section (the fluid is
    /// the liquid).
    explicit DemSide(const Foam::Time& runTime);

    dem::Simulation& sim() { return demCase_->sim; }
    /// Gravity, the one value both sides take.
    Foam::vector gravity() const;

    /// Starts the DEM at the fluid's time: fresh at 0, else from its restart there (a fatal
    /// error if it has none at that time). Installs the stop handlers.
    void start();
    /// The start's log line: particles, the DEM's step, its steps per fluid step deltaT.
    void report(Foam::scalar deltaT);
    /// True when the run started from a restart.
    bool restarted() const { return restarted_; }
    /// The DEM's own steps up to the fluid's time t.
    void advanceTo(Foam::scalar t);
    /// A DEM restart (every fluid write; and before stopping on a signal).
    void saveRestart();

    /// The fluid's walls that stand for DEM walls move as those do: every wall patch named as
    /// a DEM wall, with U of type fixedValue, takes that wall's surface velocity at each face
    /// centre (a turning mill shell, a moving plate; the mesh itself stays where it is). In a
    /// closed domain (`closed`: the pressure needs a reference) only the part along each face:
    /// the fluid's volume cannot change there, and a turning shell's velocity at face centres
    /// whose points were written to a few digits crosses the faces by round-off, which the
    /// pressure's flux balance (adjustPhi) refuses once the flow inside is slow. Says on the
    /// first call which patches it drives.
    void moveWallPatches(Foam::volVectorField& U, bool closed);
    /// The signal that stopped any rank (0: none), the same on all of them.
    static Foam::label stopSignal();
    void finish();

  private:
    const Foam::Time& runTime_;
    std::unique_ptr<dem::Case> demCase_;
    std::unique_ptr<dem::CaseRun> run_;
    bool restarted_ = false;
    bool saidPatches_ = false;
};

} // namespace demfoam
