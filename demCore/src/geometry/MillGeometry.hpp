// A grinding mill's shell, generated: a cylinder of given diameter and length with N lifter bars
// along it (trapezoidal cross-section: height above the shell, top width, face angle from the
// radial direction) and, optionally, flat end walls. The result is a closed triangle surface with
// normals facing the charge, ready for a MeshWall or for writing as STL.
#pragma once

#include "mesh/StlFile.hpp"

#include <vector>

namespace dem {

struct LifterSpec {
    int count = 0;
    double height = 0.0;    ///< above the shell, radially, m
    double topWidth = 0.0;  ///< m
    double faceAngle = 0.0; ///< of each face from the radial direction, degrees (0: square bar)
};

struct MillSpec {
    double diameter = 1.0; ///< inside the shell, m
    double length = 0.5;
    Vec3 centre = Vec3::Zero(); ///< middle of the axis
    Vec3 axis = Vec3::UnitX();  ///< unit
    LifterSpec lifters;
    bool endWalls = true;
    int segments = 96; ///< facets around the shell between lifters' worth of arc
};

/// The cross-section as a closed polygon in the plane square to the axis, counter-clockwise,
/// in the mill's own (u, v) coordinates about the axis. Lifters are centred at angles 2 pi k / N.
std::vector<Eigen::Vector2d> millProfile(const MillSpec& m);

/// Triangles of the shell (the profile swept along the length) and of the end walls.
std::vector<Triangle> millTriangles(const MillSpec& m);

/// About how many triangles millTriangles(m) makes (an upper estimate, from the parameters
/// alone, allocating nothing): the profile's facets (segments, four more a lifter) times the
/// shell's slices along the length (as long as a facet is wide), and the end walls' rings.
/// For the triangle budget, checked before the wall is built.
double millTriangleEstimate(const MillSpec& m);

/// Base width of a lifter on the shell (from its top width, height and face angle).
double lifterBaseWidth(const MillSpec& m);

/// Whether the lifters' bases fit around the shell without overlapping.
bool liftersFit(const MillSpec& m);

} // namespace dem
