#include "geometry/ScreenDeckGeometry.hpp"

#include "core/Error.hpp"

#include <cmath>

namespace dem {

DeckLayout deckLayout(const ScreenDeckSpec& s) {
    if (!(s.aperture > 0) || !(s.width > 0) || s.panels.empty() || !(s.openArea > 0) ||
        !(s.openArea <= 0.9) || s.thickness < 0 || (s.slotted && !(s.slotLength > 0)))
        throw CaseError("screen deck: aperture, width (and slot length) must be positive, the "
                        "open area in (0, 0.9], the thickness >= 0, with at least one panel");
    DeckLayout L;
    const double a = s.aperture, b = s.slotted ? s.slotLength : s.aperture;
    // (a + w)(b + w) = a b / openArea
    const double sum = a + b, prod = a * b;
    L.bar = 0.5 * (-sum + std::sqrt(sum * sum - 4.0 * prod * (1.0 - 1.0 / s.openArea)));
    L.pitchAcross = a + L.bar;
    L.pitchAlong = b + L.bar;
    L.cellsAcross = std::max(1, static_cast<int>(std::round(s.width / L.pitchAcross)));
    L.width = L.cellsAcross * L.pitchAcross;
    for (const ScreenPanel& p : s.panels) {
        if (!(p.length > 0) || !(std::abs(p.angle) < 80))
            throw CaseError("screen deck: each panel needs a positive length and |angle| < 80");
        L.cellsAlong.push_back(std::max(1, static_cast<int>(std::round(p.length / L.pitchAlong))));
    }
    L.openArea = prod / (L.pitchAcross * L.pitchAlong);
    return L;
}

std::vector<Triangle> screenDeckTriangles(const ScreenDeckSpec& s) {
    const DeckLayout L = deckLayout(s);
    const double a = s.aperture, b = s.slotted ? s.slotLength : s.aperture, w = L.bar;
    std::vector<Triangle> out;
    // grid lines within one cell: bar, aperture, bar (half bars at the cell's edges)
    auto lines = [](int cells, double pitch, double hole, double bar) {
        std::vector<double> v;
        for (int k = 0; k < cells; ++k) {
            v.push_back(k * pitch);
            v.push_back(k * pitch + 0.5 * bar);
            v.push_back(k * pitch + 0.5 * bar + hole);
        }
        v.push_back(cells * pitch);
        return v;
    };
    const std::vector<double> vs = lines(L.cellsAcross, L.pitchAcross, a, w);
    Vec3 start = s.origin; // feed edge of the current panel, middle of the width, top surface
    for (std::size_t pi = 0; pi < s.panels.size(); ++pi) {
        const double ang = s.panels[pi].angle * kPi / 180.0;
        const Vec3 along(std::cos(ang), 0.0, -std::sin(ang)); // downhill
        const Vec3 across = Vec3::UnitY();
        const Vec3 up = along.cross(across); // the top surface's normal (towards the particles)
        const int nu = L.cellsAlong[pi];
        const std::vector<double> us = lines(nu, L.pitchAlong, b, w);
        auto top = [&](std::size_t i, std::size_t j) {
            return Vec3(start + us[i] * along + (vs[j] - 0.5 * L.width) * across);
        };
        auto bottom = [&](std::size_t i, std::size_t j) {
            return Vec3(top(i, j) - s.thickness * up);
        };
        auto isHole = [](std::size_t i, std::size_t j) { return i % 3 == 1 && j % 3 == 1; };
        for (std::size_t i = 0; i + 1 < us.size(); ++i)
            for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
                if (isHole(i, j)) {
                    if (s.thickness > 0) { // the aperture's four walls, facing into it
                        addQuad(out, top(i, j), bottom(i, j), bottom(i, j + 1), top(i, j + 1));
                        addQuad(out, top(i + 1, j + 1), bottom(i + 1, j + 1), bottom(i + 1, j),
                                top(i + 1, j));
                        addQuad(out, top(i, j + 1), bottom(i, j + 1), bottom(i + 1, j + 1),
                                top(i + 1, j + 1));
                        addQuad(out, top(i + 1, j), bottom(i + 1, j), bottom(i, j), top(i, j));
                    }
                    continue;
                }
                // (along x across) = up: this order faces up
                addQuad(out, top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1));
                if (s.thickness > 0)
                    addQuad(out, bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1),
                            bottom(i + 1, j));
            }
        if (s.thickness > 0) {
            const std::size_t ni = us.size() - 1, nj = vs.size() - 1;
            for (std::size_t i = 0; i < ni; ++i) { // the long sides
                addQuad(out, top(i, 0), bottom(i, 0), bottom(i + 1, 0), top(i + 1, 0));
                addQuad(out, top(i + 1, nj), bottom(i + 1, nj), bottom(i, nj), top(i, nj));
            }
            if (pi == 0) // the feed edge
                for (std::size_t j = 0; j < nj; ++j)
                    addQuad(out, top(0, j + 1), bottom(0, j + 1), bottom(0, j), top(0, j));
            if (pi + 1 == s.panels.size()) // the discharge edge
                for (std::size_t j = 0; j < nj; ++j)
                    addQuad(out, top(ni, j), bottom(ni, j), bottom(ni, j + 1), top(ni, j + 1));
        }
        // the next panel's feed edge, computed as top() computes its vertices there, so that the
        // panels share them exactly (weld: one edge at the joint, not two)
        start = start + us.back() * along;
    }
    return out;
}

} // namespace dem
