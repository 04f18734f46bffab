// The kinds of contact the contact analyses report apart: each pair of particle materials
// ("glass-glass", the two names sorted by material index) and each material with each wall
// ("glass-wall_drum").
#pragma once

#include <string>
#include <tuple>

namespace dem {

class Simulation;

/// A kind as a sortable key: (material, other material, -1) for a pair, materials ordered;
/// (material, -1, wall) with a wall.
using ContactKindKey = std::tuple<int, int, int>;

ContactKindKey contactKindKey(int materialI, int materialJ, int wall);

/// The kind's name, as the output files are named.
std::string contactKindName(const Simulation& sim, const ContactKindKey& key);

} // namespace dem
