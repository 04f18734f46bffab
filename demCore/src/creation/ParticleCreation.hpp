// Particle creation at the start of a run: fill a region (Region.hpp) with a size distribution
// (SizeDistribution.hpp) and shapes, or read positions from a file. Insertion never creates
// overlaps.
#pragma once

#include "creation/Region.hpp"
#include "creation/SizeDistribution.hpp"
#include "particles/ParticleStore.hpp"

#include <memory>
#include <random>
#include <string>
#include <vector>

namespace dem {

class Dict;

/// The shapes of created particles: spheres, or superquadrics whose exponents and aspect ratios
/// are each fixed or drawn per particle (any SizeDistribution kind). A superquadric is scaled
/// so that its volume is that of the sphere of the drawn diameter (volume-equivalent size).
class ShapeDistribution {
  public:
    /// Reads {type: sphere|superquadric, exponent | exponentAxial + exponentRadial,
    /// aspectRatioB, aspectRatioC, orientation}; each number may be a distribution block.
    static ShapeDistribution read(const Dict& d);
    bool spheres() const { return !superquadric_; }
    /// The shape of a particle of volume-equivalent diameter d.
    Superquadric sample(double d, std::mt19937_64& rng) const;
    /// Its orientation: uniformly random, or the fixed one given.
    Quat orientation(std::mt19937_64& rng) const;

  private:
    bool superquadric_ = false;
    bool twoExponents_ = false;
    SizeDistribution n1_ = SizeDistribution::fixed(2.0), n2_ = SizeDistribution::fixed(2.0);
    SizeDistribution b_ = SizeDistribution::fixed(1.0), c_ = SizeDistribution::fixed(1.0);
    bool randomOrientation_ = true;
    Quat fixed_ = Quat::Identity();
};

struct FillRequest {
    Region region = Region::box(Vec3::Zero(), Vec3::Ones());
    SizeDistribution sizes = SizeDistribution::fixed(1.0);
    ShapeDistribution shapes; ///< spheres unless set
    int material = 0;
    double density = 1.0;
    double packing = 0.0; ///< target solid fraction (used when count == 0)
    std::size_t count = 0;
    Vec3 velocity = Vec3::Zero();
    bool lattice = false; ///< place on a jittered cubic lattice (dense fills)
};

/// Adds particles to p without overlapping each other or those already there. Throws CaseError
/// (with `where` in the message) when the request cannot be met.
std::size_t fillRegion(ParticleStore& p, const FillRequest& req, std::mt19937_64& rng,
                       const std::string& where);

/// Reads whitespace columns "x y z diameter [vx vy vz]" ('#' comments) from a file.
std::size_t readParticleFile(ParticleStore& p, const std::string& file, int material,
                             double density);

} // namespace dem
