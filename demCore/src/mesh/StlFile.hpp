// STL files: the triangle soups CAD tools and mesh generators write. Both flavours are read
// (ASCII "solid ... facet normal ... endsolid" and binary: an 80-byte header, a triangle count,
// 50 bytes per triangle) and told apart by content, not by name: some binary files begin with
// the word "solid" too. Facet normals in the file are ignored; the vertex order (counter-clockwise
// seen from outside) defines the orientation, as the format says.
#pragma once

#include "core/Types.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace dem {

using Triangle = std::array<Vec3, 3>;

/// The quad a-b-c-d (in order around it) as the triangles (a, b, c) and (a, c, d), both facing
/// the side (b - a) x (c - a) points to.
inline void addQuad(std::vector<Triangle>& out, const Vec3& a, const Vec3& b, const Vec3& c,
                    const Vec3& d) {
    out.push_back({a, b, c});
    out.push_back({a, c, d});
}

/// Reads an STL file; throws CaseError naming the file (and the line, for ASCII) when it is not
/// one.
std::vector<Triangle> readStl(const std::filesystem::path& file);

/// Writes triangles as STL (binary by default, ASCII on request), atomically: a reader never
/// sees a half-written file. The facet normals written are the unit normals of the vertex order.
void writeStl(const std::filesystem::path& file, const std::vector<Triangle>& triangles,
              bool ascii = false, const std::string& solidName = "demfoam");

} // namespace dem
