// 'screenDeck': a deck of panels at their own angles with square or slotted apertures
// (geometry/ScreenDeckGeometry.hpp); open by design at its edges.
#include "case/ParticleBudget.hpp"
#include "case/WallTypeTable.hpp"
#include "geometry/ScreenDeckGeometry.hpp"
#include "io/Dict.hpp"

namespace dem {

void readScreenDeckWall(const WallInput& in) {
    const Dict& w = in.dict;
    ScreenDeckSpec s;
    s.origin = w.getVec3("origin", Vec3::Zero());
    s.width = w.getPositive("width");
    s.panels.clear();
    for (const Dict& pd : w.list("panels")) {
        ScreenPanel panel;
        panel.length = pd.getPositive("length");
        panel.angle = pd.getInRange("angle", -79.0, 79.0);
        pd.rejectUnknown();
        s.panels.push_back(panel);
    }
    if (s.panels.empty()) w.fail("panels", "at least one panel {length, angle}");
    const Dict ap = w.sub("aperture");
    s.slotted = ap.getChoice("shape", {"square", "slot"}) == "slot";
    s.aperture = ap.getPositive("size");
    if (s.slotted) s.slotLength = ap.getPositive("slotLength");
    s.openArea = ap.getInRange("openArea", 0.01, 0.9);
    ap.rejectUnknown();
    s.thickness = w.getNonNegative("thickness", 0.0);
    // apertures at most (a cell is at least an aperture), about 16 triangles each with the
    // bars and the holes' walls
    double cells = 0;
    for (const ScreenPanel& pn : s.panels)
        cells +=
            (s.width / s.aperture + 1) * (pn.length / (s.slotted ? s.slotLength : s.aperture) + 1);
    TriangleBudget::check(ap, "size", 16 * cells, "its apertures would make about");
    const Motion m = in.motion(s.origin, Vec3::UnitZ());
    in.addMesh(screenDeckTriangles(s), m, true);
}

} // namespace dem
