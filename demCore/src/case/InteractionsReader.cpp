// 'interactions': the contact law of each pair of materials, chosen by name from the table of
// laws (laws/ContactLawTable.hpp), and the check that every pair that can meet has one.
#include "case/CaseReaders.hpp"

#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "laws/ContactLawTable.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace dem {

void readInteractions(const Dict& root, Simulation& sim) {
    const int nm = static_cast<int>(sim.materials.size());
    sim.lawIndex.assign(nm * nm, -1);
    // heaviest and largest particle per material, for the laws' stiffness-from-overlap helper
    std::vector<double> maxMass(nm, 0.0), maxDiam(nm, 0.0);
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        const int t = sim.particles.type[i];
        maxMass[t] = std::max(maxMass[t], sim.particles.mass[i]);
        maxDiam[t] = std::max(maxDiam[t], 2 * sim.particles.radius[i]);
    }
    for (const Dict& d : root.list("interactions")) {
        const std::vector<std::string> between = d.getStringList("between");
        if (between.size() != 2) d.fail("between", "a list of two material names");
        int ab[2];
        for (int k = 0; k < 2; ++k) {
            ab[k] = sim.materialIndex(between[k]);
            if (ab[k] < 0) {
                std::string list;
                for (const auto& m : sim.materials)
                    list += (list.empty() ? "" : ", ") + m.name;
                d.fail("between", "names of materials defined under 'materials' (" + list + "; '" +
                                      between[k] + "' is not one)");
            }
        }
        if (sim.lawIndex[ab[0] * nm + ab[1]] >= 0)
            d.fail("between", "a material pair not already given an interaction");
        // a wall (no particles of its material) is infinitely heavy: m* = m of the particle
        const double ma = maxMass[ab[0]], mb = maxMass[ab[1]];
        const double mEff = (ma > 0 && mb > 0) ? ma * mb / (ma + mb) : std::max(ma, mb);
        const ContactLawInput in{d, sim.materials[ab[0]], sim.materials[ab[1]], mEff,
                                 std::max(maxDiam[ab[0]], maxDiam[ab[1]])};
        try {
            sim.setLaw(ab[0], ab[1], makeContactLaw(in));
        } catch (const std::invalid_argument& e) {
            d.failHere(e.what());
        }
        d.rejectUnknown();
    }
}

/// Every pair that can meet (particle-particle, particle-wall) must have a law.
void checkInteractionsComplete(const Dict& root, const Simulation& sim) {
    std::set<int> partMats(sim.particles.type.begin(), sim.particles.type.end());
    for (const auto& e : sim.expectedParticles())
        partMats.insert(e.type);
    const std::string missing = sim.missingLaws(partMats);
    if (!missing.empty())
        throw CaseError(root.where("interactions") + ": 'interactions': no interaction given for " +
                        missing + " (add an entry with 'between: [a, b]')");
}

} // namespace dem
