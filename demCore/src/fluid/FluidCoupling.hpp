// The DEM side of fluid coupling (unresolved CFD-DEM), with no CFD types in it: the fluid solver
// reads each particle's position, velocity, volume and shape, and gives back the force and
// torque the fluid puts on it. The DEM adds those to every step until the next exchange
// (ParticleStore::fluidForce), so N DEM steps run per fluid step with the loads held, as the
// fluid's own momentum source is held over its step: what the particles receive over the
// interval is exactly what the fluid gives (coupling/, docs/models/coupling.md).
#pragma once

#include "particles/ParticleStore.hpp"

#include <vector>

namespace dem {

/// Volume of particle i, m^3 (the superquadric's own, not its bounding sphere's).
double particleVolume(const ParticleStore& p, std::size_t i);

/// The sample points of one shape in its own frame: `perAxis` lattice cells across the longest
/// axis, as many of the same size across the others as fit, and the cell centres that lie
/// inside the true shape (the superquadric inside function); a body too thin for the lattice
/// gets its centre. It depends on the shape alone, so a caller that maps many particles builds
/// it once per shape (for spheres once: the unit sphere's, scaled by each radius).
struct SampleLattice {
    std::vector<Vec3> offsets; ///< body frame, m
    double pitch = 0;          ///< the lattice spacing h, m: each point stands for an h^3 cube
    double spread = 0;         ///< the largest |offset|, m
};
/// shape: the superquadric, or nullptr for a sphere of radius halfAxes.x().
SampleLattice sampleLattice(const Vec3& halfAxes, const Superquadric* shape, int perAxis);

/// Points spread evenly through the volume of particle i, each standing for an equal share of
/// it (world frame, appended to out): its shape's sampleLattice, turned and moved with it, so
/// void fraction sampling follows the true shape. Returns how many were appended.
std::size_t volumeSamplePoints(const ParticleStore& p, std::size_t i, int perAxis,
                               std::vector<Vec3>& out);

/// Sets the fluid loads of every owned particle (arrays indexed as the store is now), from the
/// next step on: the new loads act over exactly the following steps.
void setFluidLoads(ParticleStore& p, const std::vector<Vec3>& force,
                   const std::vector<Vec3>& torque);

/// Total fluid force on the particles (the momentum the fluid gives them per second), N.
Vec3 totalFluidForce(const ParticleStore& p);

} // namespace dem
