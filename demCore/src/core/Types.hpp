// Basic value types shared by every demCore module.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace dem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using ParticleId = std::int64_t;

/// For the few small functions of the per-contact path that must be inlined into the loops
/// whatever the compiler's size heuristics say.
#define DEM_ALWAYS_INLINE inline __attribute__((always_inline))

constexpr double kPi = 3.14159265358979323846;

} // namespace dem
