#include "io/XdmfIndex.hpp"

#include "io/AtomicFile.hpp"

#include <sstream>

namespace dem {

std::string xdmfItem(const std::string& file, const XdmfArray& a) {
    std::ostringstream d;
    d << "<DataItem Dimensions=\"" << a.dims << (a.comps > 1 ? " " + std::to_string(a.comps) : "")
      << "\" NumberType=\"" << a.numberType << "\" Precision=\"" << a.precision
      << "\" Format=\"HDF\">" << file << ":/" << a.dataset << "</DataItem>";
    return d.str();
}

std::string xdmfAttribute(const std::string& file, const std::string& name, const XdmfArray& a,
                          const char* center) {
    const char* type = a.comps == 1   ? "Scalar"
                       : a.comps == 3 ? "Vector"
                       : a.comps == 9 ? "Tensor"
                                      : "Matrix";
    return "    <Attribute Name=\"" + name + "\" AttributeType=\"" + type + "\" Center=\"" +
           center + "\">\n     " + xdmfItem(file, a) + "\n    </Attribute>\n";
}

std::string xdmfTriangleSurface(const std::string& file, std::size_t nTriangles,
                                std::size_t nVertices) {
    const std::string nt = std::to_string(nTriangles), nv = std::to_string(nVertices);
    return "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" + nt + "\">\n     " +
           xdmfItem(file, {"triangles", nt, 3, "Int", 8}) +
           "\n    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n     " +
           xdmfItem(file, {"points", nv, 3}) + "\n    </Geometry>\n";
}

std::string xdmfDimensions(const std::array<int, 3>& n) {
    return std::to_string(n[2]) + " " + std::to_string(n[1]) + " " + std::to_string(n[0]);
}

std::string xdmfStructuredGrid(const std::string& file, const std::string& dims) {
    return "    <Topology TopologyType=\"3DSMesh\" Dimensions=\"" + dims +
           "\"/>\n    <Geometry GeometryType=\"XYZ\">\n     " +
           xdmfItem(file, {"points", dims, 3}) + "\n    </Geometry>\n";
}

void writeXdmfIndex(const std::filesystem::path& target, const std::string& name,
                    const std::vector<XdmfGrid>& grids) {
    std::ostringstream x;
    x.precision(17);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"2.0\">\n <Domain>\n"
      << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfGrid& g : grids)
        x << "   <Grid Name=\"" << g.file << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << g.time << "\"/>\n"
          << g.topology << "   </Grid>\n";
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    writeFileAtomically(target, x.str());
}

} // namespace dem
