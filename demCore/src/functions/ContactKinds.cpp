#include "functions/ContactKinds.hpp"

#include "sim/Simulation.hpp"

#include <algorithm>

namespace dem {

ContactKindKey contactKindKey(int materialI, int materialJ, int wall) {
    if (wall >= 0) return {materialI, -1, wall};
    return {std::min(materialI, materialJ), std::max(materialI, materialJ), -1};
}

std::string contactKindName(const Simulation& sim, const ContactKindKey& key) {
    auto material = [&](int m) {
        return m >= 0 && static_cast<std::size_t>(m) < sim.materials.size()
                   ? sim.materials[static_cast<std::size_t>(m)].name
                   : "material" + std::to_string(m);
    };
    const auto [a, b, wall] = key;
    if (wall >= 0) {
        const auto w = static_cast<std::size_t>(wall);
        return material(a) + "-wall_" +
               (w < sim.walls.size() ? sim.walls[w]->name() : std::to_string(w));
    }
    return material(a) + "-" + material(b);
}

} // namespace dem
