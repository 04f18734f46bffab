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

/// Points spread evenly through the volume of particle i, each standing for an equal share of
/// it (world frame, appended to out). `perAxis` lattice points along the longest half axis:
/// points of a regular lattice over the body's bounding box that lie inside its true shape
/// (the superquadric inside function), so void fraction sampling follows the shape. A body too
/// thin for the lattice gets its centre. Returns how many were appended.
std::size_t volumeSamplePoints(const ParticleStore& p, std::size_t i, int perAxis,
                               std::vector<Vec3>& out);

/// Sets the fluid loads of every owned particle (arrays indexed as the store is now), from the
/// next step on: the new loads act over exactly the following steps.
void setFluidLoads(ParticleStore& p, const std::vector<Vec3>& force,
                   const std::vector<Vec3>& torque);

/// Total fluid force on the particles (the momentum the fluid gives them per second), N.
Vec3 totalFluidForce(const ParticleStore& p);

} // namespace dem
