// Restart files: the complete state of a run (particles in their current order, neighbour-list
// reference positions and contact history, wall contact history, the collisions being followed,
// energy tally, RNG state, clock)
// so that a restarted run continues bit for bit as if never stopped. Each file also records the
// contact models with their coefficients, so it describes itself.
//
// Layout: restart/restart_<step>.bin, and restart/latest naming the newest. Both are written
// atomically; the two newest files are kept.
#pragma once

#include "core/Error.hpp"
#include "sim/Simulation.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace dem {

/// First and last 16 bytes of every restart file (the format version is in it).
inline constexpr char kRestartMagic[16] = "DEMFOAM-RST-v10";

/// Values the driver keeps across a restart (running averages and the like).
using RestartExtras = std::map<std::string, double>;

void writeRestart(const std::filesystem::path& dir, const Simulation& sim,
                  const RestartExtras& extras);

/// Path of the newest complete restart in `dir` (the one restart/latest names), if any.
std::optional<std::filesystem::path> newestRestart(const std::filesystem::path& dir);

/// The same; throws RunError if there is none.
std::filesystem::path latestRestart(const std::filesystem::path& dir);

/// restartAt found no restart at the time asked for.
class RestartNotFound : public RunError {
  public:
    using RunError::RunError;
};

/// The time a restart file was written at, from its header alone; NaN if it is not one.
double restartFileTime(const std::filesystem::path& file);

/// The restart in `dir` written within `tolerance` of `time` (a coupled run continues from the
/// fluid's start time, which need not be the newest); throws RunError naming the times there
/// are (RestartNotFound).
std::filesystem::path restartAt(const std::filesystem::path& dir, double time, double tolerance);

/// Loads a restart into a simulation already set up from the same case (materials, laws,
/// walls); replaces its particles and state.
void readRestart(const std::filesystem::path& file, Simulation& sim, RestartExtras& extras);

/// Text describing every contact model and its coefficients.
std::string describeModels(const Simulation& sim);

} // namespace dem
