// The XDMF index files ParaView opens a series of HDF5 records through: a temporal collection
// of uniform grids, one per record, whose arrays live in the records' HDF5 files. Snapshots,
// wall stresses and coarse-grained fields each describe their grid (topology, geometry) and
// fields; this writes the XML around them, atomically.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace dem {

/// One HDF5 array: its dataset name, its shape ("N", or a structured grid's "nz ny nx") and
/// components per entry.
struct XdmfArray {
    std::string dataset;
    std::string dims;
    int comps = 1;
    const char* numberType = "Float";
    int precision = 8;
};

/// <DataItem ...>file:/dataset</DataItem>
std::string xdmfItem(const std::string& file, const XdmfArray& a);

/// An attribute (Scalar, Vector or Tensor by its components) centred on "Node" or "Cell".
std::string xdmfAttribute(const std::string& file, const std::string& name, const XdmfArray& a,
                          const char* center);

/// The <Topology> and <Geometry> of a triangle surface whose record holds "triangles"
/// (nTriangles x 3 vertex numbers) and "points" (nVertices x 3).
std::string xdmfTriangleSurface(const std::string& file, std::size_t nTriangles,
                                std::size_t nVertices);

/// A structured grid's Dimensions: its point counts n[0] x n[1] x n[2] (n[0] fastest), written
/// slowest first as XDMF wants them.
std::string xdmfDimensions(const std::array<int, 3>& n);

/// The <Topology> and <Geometry> of a structured grid (3DSMesh) of Dimensions dims whose record
/// holds "points".
std::string xdmfStructuredGrid(const std::string& file, const std::string& dims);

struct XdmfGrid {
    std::string file; ///< the record's HDF5 file, relative to the index
    double time = 0.0;
    std::string topology; ///< the <Topology> and <Geometry> elements, and the attributes
};

/// Writes the collection `name` of `grids` to `target` (atomically).
void writeXdmfIndex(const std::filesystem::path& target, const std::string& name,
                    const std::vector<XdmfGrid>& grids);

} // namespace dem
