// An HDF5 file written atomically: datasets are built in memory, and commit() writes the file's
// image to a temporary sibling and renames it over the target (writeFileAtomically), so a
// reader (ParaView, a restart) never meets a half-written file, and a full disk is one checked
// write that fails with the system's reason.
#pragma once

#include "core/Types.hpp"

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dem {

/// How the floating-point datasets are stored.
struct Hdf5Storage {
    bool single = false; ///< as 32-bit floats (converted from the doubles given)
    int compression = 0; ///< gzip level 0-9 (0: none; else chunked, byte-shuffled, deflated)
};

class Hdf5Output {
  public:
    explicit Hdf5Output(std::filesystem::path target, Hdf5Storage storage = {});
    ~Hdf5Output(); ///< without commit(): nothing is written
    Hdf5Output(const Hdf5Output&) = delete;
    Hdf5Output& operator=(const Hdf5Output&) = delete;

    /// An n x comps dataset (1-D when comps == 1) of doubles, 64-bit or 32-bit integers.
    void write(const char* name, const double* data, std::size_t n, int comps = 1);
    void write(const char* name, const std::int64_t* data, std::size_t n, int comps = 1);
    void write(const char* name, const int* data, std::size_t n, int comps = 1);
    /// An n x 3 dataset of points or vectors.
    void write(const char* name, const std::vector<Vec3>& v);
    void attribute(const char* name, double v);
    void attribute(const char* name, unsigned long long v);

    /// Closes the file and renames it over the target.
    void commit();

  private:
    void dataset(const char* name, hid_t type, const void* data, std::size_t n, int comps);
    std::filesystem::path target_;
    Hdf5Storage storage_;
    hid_t file_ = -1;
};

} // namespace dem
