// Particle snapshots: one HDF5 file per output time in particles/, and particles/particles.xdmf,
// a temporal collection of Polyvertex grids that ParaView opens directly. Both are written
// atomically; the XDMF is rebuilt from the snapshot files on disk, so it never names a file that
// is missing.
#pragma once

#include "particles/ParticleStore.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem {

/// How snapshots are stored (case file: output.particles.fields / precision / compression).
struct SnapshotOptions {
    /// the fields written (names of snapshotFields()); empty: all. position and radius are
    /// always written (the grid's points; the snapshot's particle count is read from radius).
    std::vector<std::string> fields;
    bool single = false; ///< floating-point fields in single precision (ids and types as they are)
    int compression = 0; ///< gzip level 0-9 (0: none), with HDF5's byte shuffle before it
    bool wants(const std::string& field) const;
};

struct SnapshotInfo {
    std::string file; ///< name relative to particles/
    double time;
    std::size_t count;
    /// how this file stores them (a restarted run may have changed the options)
    std::vector<std::string> fields;
    bool single = false;
};

class SnapshotWriter {
  public:
    explicit SnapshotWriter(std::filesystem::path dir, SnapshotOptions options = {})
        : dir_(std::move(dir)), options_(std::move(options)) {}

    /// Fresh run: removes snapshots of an earlier run. Restart: keeps those up to `time`.
    void start(bool restart, double time);

    /// Writes the snapshot for this step and refreshes the XDMF index.
    void write(const ParticleStore& p, double time, std::uint64_t step);

    const std::vector<SnapshotInfo>& snapshots() const { return snaps_; }
    std::filesystem::path xdmfPath() const { return dir_ / "particles.xdmf"; }

  private:
    void writeIndex() const;
    std::filesystem::path dir_;
    SnapshotOptions options_;
    std::vector<SnapshotInfo> snaps_;
};

/// Reads the time and count of a snapshot file; false if it is not a complete snapshot.
bool readSnapshotInfo(const std::filesystem::path& file, SnapshotInfo& info);

/// Datasets every snapshot holds: name, components per particle.
const std::vector<std::pair<std::string, int>>& snapshotFields();

} // namespace dem
