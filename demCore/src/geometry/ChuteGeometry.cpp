#include "geometry/ChuteGeometry.hpp"

#include "core/Error.hpp"
#include "io/NumberRows.hpp"

#include <cmath>

namespace dem {

std::vector<Triangle> chuteTriangles(const ChuteSpec& c) {
    if (!(c.length > 0) || !(c.width > 0) || c.sideHeight < 0 || !(std::abs(c.angle) < 89))
        throw CaseError("chute: length and width must be positive, sideHeight >= 0, |angle| < 89");
    const double a = c.angle * kPi / 180.0;
    const Vec3 along(std::cos(a), 0.0, -std::sin(a)), across = Vec3::UnitY(), up = Vec3::UnitZ();
    const double cell = c.cell > 0 ? c.cell : c.width / 10.0;
    const int nu = std::max(1, static_cast<int>(std::round(c.length / cell)));
    const int nv = std::max(1, static_cast<int>(std::round(c.width / cell)));
    const int nh =
        c.sideHeight > 0 ? std::max(1, static_cast<int>(std::round(c.sideHeight / cell))) : 0;
    auto floorAt = [&](int i, int j) {
        return Vec3(c.origin + (c.length * i / nu) * along +
                    (c.width * j / nv - 0.5 * c.width) * across);
    };
    std::vector<Triangle> out;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) // along x across = the floor's upward normal
            addQuad(out, floorAt(i, j), floorAt(i + 1, j), floorAt(i + 1, j + 1),
                    floorAt(i, j + 1));
    for (int k = 0; k < nh; ++k) {
        const double h0 = c.sideHeight * k / nh, h1 = c.sideHeight * (k + 1) / nh;
        for (int i = 0; i < nu; ++i) {
            // side at -width/2 faces +y, at +width/2 faces -y
            addQuad(out, floorAt(i, 0) + h0 * up, floorAt(i, 0) + h1 * up,
                    floorAt(i + 1, 0) + h1 * up, floorAt(i + 1, 0) + h0 * up);
            addQuad(out, floorAt(i, nv) + h0 * up, floorAt(i + 1, nv) + h0 * up,
                    floorAt(i + 1, nv) + h1 * up, floorAt(i, nv) + h1 * up);
        }
    }
    return out;
}

std::vector<Triangle> terrainTriangles(const std::vector<std::vector<double>>& z, double x0,
                                       double y0, double dx, double dy) {
    std::vector<Triangle> out;
    auto at = [&](std::size_t i, std::size_t j) {
        return Vec3(x0 + static_cast<double>(i) * dx, y0 + static_cast<double>(j) * dy, z[i][j]);
    };
    for (std::size_t i = 0; i + 1 < z.size(); ++i)
        for (std::size_t j = 0; j + 1 < z[i].size(); ++j) {
            if ((i + j) % 2 == 0) {
                out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
            } else {
                out.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
                out.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            }
        }
    return out;
}

std::vector<std::vector<double>> readHeightGrid(const std::filesystem::path& file) {
    std::vector<std::vector<double>> z;
    for (NumberRow& row : readNumberRows(file, "height grid", "a height (a number)")) {
        if (!z.empty() && row.values.size() != z.front().size())
            throw CaseError(rowWhere(file, row) + std::to_string(row.values.size()) +
                            " heights, the first row has " + std::to_string(z.front().size()));
        z.push_back(std::move(row.values));
    }
    if (z.size() < 2 || z.front().size() < 2)
        throw CaseError(file.string() + ": a height grid needs at least 2 rows of 2 heights");
    return z;
}

} // namespace dem
