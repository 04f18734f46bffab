#include "mesh/StlFile.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CaseError(file.string() + ": cannot open the STL file");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A binary STL holds exactly 84 + 50 n bytes for the count n in its header.
bool looksBinary(const std::string& data) {
    if (data.size() < 84) return false;
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    return data.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

std::vector<Triangle> parseBinary(const std::string& data) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    std::vector<Triangle> out(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const char* rec = data.data() + 84 + 50 * static_cast<std::size_t>(t) + 12; // skip normal
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 3; ++k) {
                float f;
                std::memcpy(&f, rec + 4 * (3 * v + k), 4);
                out[t][v][k] = f;
            }
    }
    return out;
}

std::vector<Triangle> parseAscii(const fs::path& file, const std::string& data) {
    std::istringstream in(data);
    std::string line;
    std::vector<Triangle> out;
    Triangle tri;
    int nv = 0, lineNo = 0;
    bool sawSolid = false;
    auto fail = [&](const std::string& what) {
        throw CaseError(file.string() + ":" + std::to_string(lineNo) + ": " + what);
    };
    while (std::getline(in, line)) {
        ++lineNo;
        std::istringstream ls(line);
        std::string word;
        if (!(ls >> word)) continue;
        if (word == "solid") {
            sawSolid = true;
        } else if (word == "facet") {
            nv = 0;
        } else if (word == "vertex") {
            if (nv >= 3) fail("more than three vertices in a facet");
            Vec3& v = tri[nv++];
            if (!(ls >> v.x() >> v.y() >> v.z())) fail("expected three numbers after 'vertex'");
        } else if (word == "endloop") {
            if (nv != 3) fail("a facet needs exactly three vertices, found " + std::to_string(nv));
        } else if (word == "endfacet") {
            out.push_back(tri);
            nv = 0;
        } else if (word != "outer" && word != "endsolid") {
            fail("unexpected '" + word + "' (an ASCII STL has solid, facet, outer loop, " +
                 "vertex, endloop, endfacet, endsolid)");
        }
    }
    if (!sawSolid)
        throw CaseError(file.string() + ": not an STL file (neither 'solid ...' ASCII nor a " +
                        "binary file of 84 + 50 n bytes)");
    return out;
}

Vec3 unitNormal(const Triangle& t) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const double len = n.norm();
    return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

} // namespace

std::vector<Triangle> readStl(const fs::path& file) {
    const std::string data = slurp(file);
    std::vector<Triangle> out = looksBinary(data) ? parseBinary(data) : parseAscii(file, data);
    if (out.empty()) throw CaseError(file.string() + ": the STL file holds no triangles");
    // a binary file can hold NaN or infinite floats (an ASCII one overflowing numbers): a wall
    // with such a vertex would turn every force it touches into NaN
    for (std::size_t t = 0; t < out.size(); ++t)
        for (const Vec3& v : out[t])
            if (!v.allFinite())
                throw CaseError(file.string() + ": triangle " + std::to_string(t + 1) +
                                " has a vertex that is not a finite number");
    return out;
}

void writeStl(const fs::path& file, const std::vector<Triangle>& triangles, bool ascii,
              const std::string& solidName) {
    std::string data;
    if (ascii) {
        std::ostringstream o;
        o.precision(17);
        o << "solid " << solidName << "\n";
        for (const Triangle& t : triangles) {
            const Vec3 n = unitNormal(t);
            o << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n"
              << "    outer loop\n";
            for (const Vec3& v : t)
                o << "      vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
            o << "    endloop\n  endfacet\n";
        }
        o << "endsolid " << solidName << "\n";
        data = o.str();
    } else {
        // binary STL stores single precision: fine for geometry, which is what it is for
        data.assign(84 + 50 * triangles.size(), '\0');
        const std::string header = "binary STL written by DEMFoam: " + solidName;
        std::memcpy(&data[0], header.data(), std::min<std::size_t>(header.size(), 80));
        const auto n = static_cast<std::uint32_t>(triangles.size());
        std::memcpy(&data[80], &n, 4);
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            char* rec = &data[84 + 50 * t];
            const Vec3 nrm = unitNormal(triangles[t]);
            for (int k = 0; k < 3; ++k) {
                const float f = static_cast<float>(nrm[k]);
                std::memcpy(rec + 4 * k, &f, 4);
            }
            for (int v = 0; v < 3; ++v)
                for (int k = 0; k < 3; ++k) {
                    const float f = static_cast<float>(triangles[t][v][k]);
                    std::memcpy(rec + 12 + 4 * (3 * v + k), &f, 4);
                }
        }
    }
    writeFileAtomically(file, data);
}

} // namespace dem
