// 'materials' and the references to them.
#include "case/CaseReaders.hpp"

#include "io/Dict.hpp"

namespace dem {

void readMaterials(const Dict& root, Simulation& sim) {
    const Dict mats = root.sub("materials");
    if (mats.keys().empty()) mats.failHere("define at least one material");
    for (const std::string& name : mats.keys()) {
        const Dict m = mats.sub(name);
        Material mat;
        mat.name = name;
        mat.density = m.getNonNegative("density", 0.0);
        mat.youngsModulus = m.getNonNegative("youngsModulus", 0.0);
        mat.poissonRatio = m.getInRange("poissonRatio", -0.999, 0.4999, 0.25);
        m.rejectUnknown();
        sim.materials.push_back(mat);
    }
}

int materialRef(const Dict& d, const std::string& key, const Simulation& sim) {
    const std::string name = d.getString(key);
    const int k = sim.materialIndex(name);
    if (k < 0) {
        std::string list;
        for (const auto& m : sim.materials)
            list += (list.empty() ? "" : ", ") + m.name;
        d.fail(key, "the name of a material defined under 'materials' (" + list + ")");
    }
    return k;
}

} // namespace dem
