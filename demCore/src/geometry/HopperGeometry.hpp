// A hopper, generated: a conical one (outlet diameter, wall half-angle from the vertical, height
// of the converging part) or a wedge (outlet slot width and length, the two inclined walls at
// the half-angle, vertical end walls), each with an optional vertical bin on top (a cylinder or a
// rectangular box of the top's size). Open at the outlet and at the top; vertical is +z and the
// outlet's centre is `outlet`. Normals face the material inside.
#pragma once

#include "mesh/StlFile.hpp"

#include <vector>

namespace dem {

struct HopperSpec {
    enum class Kind { Conical, Wedge } kind = Kind::Conical;
    Vec3 outlet = Vec3::Zero(); ///< centre of the outlet opening
    double outletSize = 0.05;   ///< diameter (conical) or slot width (wedge), m
    double length = 0.1;        ///< wedge: slot length along y, m
    double halfAngle = 30.0;    ///< of the walls from the vertical, degrees
    double height = 0.1;        ///< of the converging part, m
    double binHeight = 0.0;     ///< of the vertical part above it, m
    int segments = 64;          ///< facets around a conical hopper
};

/// Half-size of the top of the converging part: outlet radius (or half width) + height tan(angle).
double hopperTopHalfSize(const HopperSpec& h);

std::vector<Triangle> hopperTriangles(const HopperSpec& h);

/// About how many triangles hopperTriangles(h) makes (from the parameters alone, allocating
/// nothing; 0 where they are not a hopper's, which hopperTriangles refuses): the facets around
/// times the slices up a cone, or a wedge's panels along and up its walls. For the triangle
/// budget.
double hopperTriangleEstimate(const HopperSpec& h);

} // namespace dem
