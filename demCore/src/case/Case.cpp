// loadCase: dem.yaml read section by section (CaseReaders.hpp) into a ready Simulation and
// its run control.
#include "case/Case.hpp"

#include "case/CaseReaders.hpp"
#include "case/WallTypeTable.hpp"
#include "core/Error.hpp"
#include "io/Dict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

namespace fs = std::filesystem;

std::unique_ptr<Case> loadCase(const fs::path& caseDir) {
    auto c = std::make_unique<Case>();
    c->dir = caseDir;
    c->file = caseDir / "dem.yaml";
    if (!fs::exists(c->file))
        throw CaseError(c->file.string() +
                        ": no case file (expected dem.yaml in the case directory)");
    const Dict root = Dict::load(c->file.string());
    // a misspelt section would otherwise show up as a missing one, or not at all
    root.rejectUnknown({"time", "gravity", "materials", "interactions", "particles", "walls",
                        "neighbour", "integration", "output", "functions", "inlets", "outlets",
                        "liquid"});
    Simulation& sim = c->sim;
    // sections are read in dependency order; 'time' needs particles and laws for t_c
    sim.gravity = root.getVec3("gravity", Vec3(0, 0, -9.81));
    readMaterials(root, sim);
    readParticles(root, sim, caseDir);
    readInletsAndOutlets(root, sim);
    double meanR = 0;
    for (double r : sim.particles.radius)
        meanR += r;
    if (!sim.particles.radius.empty()) meanR /= static_cast<double>(sim.particles.radius.size());
    readWalls(root, sim, meanR, caseDir);
    readInteractions(root, sim);
    checkInteractionsComplete(root, sim);
    readLiquid(root, sim);

    const Dict nb = root.subOrEmpty("neighbour");
    double dMin = std::numeric_limits<double>::infinity();
    for (double r : sim.particles.radius)
        dMin = std::min(dMin, 2 * r);
    for (const auto& e : sim.expectedParticles())
        dMin = std::min(dMin, 2 * e.radius);
    if (!std::isfinite(dMin)) dMin = 0.0;
    sim.skin = nb.getNonNegative("skin", 0.25 * dMin);
    sim.nearSkinFraction = nb.getNonNegative("nearSkinFraction", sim.nearSkinFraction);
    if (sim.nearSkinFraction > 1.0)
        nb.fail("nearSkinFraction", "a fraction of the skin from 0 (off) to 1");
    nb.rejectUnknown();
    const Dict integ = root.subOrEmpty("integration");
    sim.sphereOrientation = integ.getBool("sphereOrientation", true);
    integ.rejectUnknown();

    readTimeAndOutput(root, *c);
    root.rejectUnknown();
    return c;
}

} // namespace dem
