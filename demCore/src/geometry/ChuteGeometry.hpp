// Simple generated surfaces for flows down slopes: an inclined chute (a flat floor with two
// vertical side walls, running downhill along +x) and terrain from a grid of heights (for
// landslides and run-out), both as triangles with normals facing the flow.
#pragma once

#include "mesh/StlFile.hpp"

#include <filesystem>
#include <vector>

namespace dem {

struct ChuteSpec {
    Vec3 origin = Vec3::Zero(); ///< middle of the top end of the floor
    double length = 1.0;        ///< along the slope, m
    double width = 0.2;         ///< between the side walls, m
    double angle = 30.0;        ///< below the horizontal, degrees
    double sideHeight = 0.1;    ///< of the side walls above the floor, m (0: none)
    double cell = 0.0;          ///< triangle size, m (0: width / 10)
};

std::vector<Triangle> chuteTriangles(const ChuteSpec& c);

/// Heights z[i][j] at x = x0 + i dx, y = y0 + j dy, as two triangles per grid cell (the diagonal
/// alternating, so that no direction is favoured), normals up.
std::vector<Triangle> terrainTriangles(const std::vector<std::vector<double>>& z, double x0,
                                       double y0, double dx, double dy);

/// Reads a height grid: rows of whitespace-separated heights (row i is x = x0 + i dx, column j
/// is y = y0 + j dy), '#' comments; all rows the same length, at least 2 x 2. Throws CaseError
/// naming the file and line.
std::vector<std::vector<double>> readHeightGrid(const std::filesystem::path& file);

} // namespace dem
