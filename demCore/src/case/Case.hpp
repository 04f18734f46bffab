// A case: dem.yaml in a case directory, turned into a ready Simulation plus the run control
// (end time, output intervals, function objects). The case file is documented in
// docs/caseFile.md; every error names the file, line, key and what was expected.
#pragma once

#include "functions/FunctionObject.hpp"
#include "output/SnapshotWriter.hpp"
#include "sim/Simulation.hpp"

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace dem {

struct RunControl {
    double endTime = 0.0;
    double particlesInterval = 0.0; ///< snapshot interval, s (0: first and last only)
    SnapshotOptions snapshots;      ///< fields, precision and compression of the snapshots
    double restartInterval = 0.0;   ///< restart interval, s (0: at the end only)
    double logInterval = 0.0;       ///< simulated seconds between log lines
    double stepsPerCollision = 20;
    double impactVelocity = 1.0; ///< reference speed for Hertz t_c and the overlap estimate
    double collisionTime = 0.0;  ///< shortest binary collision time found
    bool userTimeStep = false;
    std::vector<std::unique_ptr<FunctionObject>> functions;
};

struct Case {
    std::filesystem::path dir;
    std::filesystem::path file; ///< dir/dem.yaml
    Simulation sim;
    RunControl control;
};

/// Reads caseDir/dem.yaml and builds everything; throws CaseError on bad input.
std::unique_ptr<Case> loadCase(const std::filesystem::path& caseDir);

struct RunOptions {
    bool restart = false;
    /// restart from the file written at this time (NaN: the newest); a coupled run passes the
    /// fluid's start time
    double restartTime = std::numeric_limits<double>::quiet_NaN();
    /// how near restartTime the file's time must be (0: half a DEM step)
    double restartTolerance = 0.0;
    int threads = 0;       ///< 0: OpenMP default
    bool terminal = false; ///< progress line with ETA instead of periodic plain lines
    bool quiet = false;
    /// Stop at the next step when SIGINT/SIGTERM arrived (demRun). A driver that must stop at a
    /// time of its own (the coupled solver, at a fluid step) turns this off and asks
    /// stopSignal() itself.
    bool stopOnSignal = true;
};

/// Runs a loaded case to its end time (or until SIGINT/SIGTERM, after writing a restart).
/// Returns the process exit code: 0 done, 130/143 stopped by a signal.
int runCase(Case& c, const RunOptions& opt);

/// Installs SIGINT/SIGTERM handlers that ask the run loop to stop cleanly.
void installStopHandlers();
/// Signal number that asked the run to stop, or 0.
int stopSignal();

} // namespace dem
