// How many particles a case may ask for, checked where it asks (a fill's count or packing, an
// inlet's rate over its time), before anything is allocated: a count of 1e11 otherwise takes
// the machine's memory for minutes before it fails with std::bad_alloc.
//
// The limit is the smaller of a fixed cap (5e7 particles, the most a run on one machine is
// meant for) and the machine's physical memory at kBytesPerParticle a particle (a sphere with
// its share of the neighbour list, contact history and outputs; a dense bed uses about that).
// The environment variable DEM_MAX_PARTICLES lowers it (a shared machine's quota, a fuzzer).
#pragma once

#include "creation/SizeDistribution.hpp"

#include <cstddef>
#include <string>

namespace dem {

class Dict;

struct ParticleBudget {
    static constexpr double kCap = 5e7;
    static constexpr double kBytesPerParticle = 1024;
    /// The most particles a case may make on this machine.
    static double limit();
    /// The machine's physical memory, bytes (0 if it cannot be read).
    static double physicalMemory();
    /// The mean particle volume of a size distribution (m^3), from a fixed sample of draws.
    static double meanVolume(const SizeDistribution& sizes);
    /// Fails d's `key` (naming the limit and why) if `n` particles are more than limit().
    /// `what`: how n came about, said with it (empty: n is the key's own value).
    static void check(const Dict& d, const std::string& key, double n, const std::string& what);
};

/// The same for the triangles a generated wall makes (a screen deck's apertures, a chute's
/// cells, a mill's or hopper's facets), estimated from its parameters before it is built: a
/// deck 2 km wide with 6 mm holes would otherwise take the memory. The limit is the smaller of
/// 2e7 triangles and physical memory at 512 B a triangle (with its search grid and
/// neighbours); DEM_MAX_TRIANGLES lowers it.
struct TriangleBudget {
    static constexpr double kCap = 2e7;
    static constexpr double kBytesPerTriangle = 512;
    static double limit();
    /// Fails d's `key` if a wall of about `n` triangles is more than limit(); `what` says how
    /// n came about.
    static void check(const Dict& d, const std::string& key, double n, const std::string& what);
};

} // namespace dem
