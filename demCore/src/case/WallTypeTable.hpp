// The run-time selection table of wall types: the 'type' of an entry of the case file's
// 'walls' list -> the reader that builds the wall and adds it to the simulation. A new wall type
// is one new file under case/walls/ (its reader, and its geometry if that is new) plus one row
// in WallTypeTable.cpp.
#pragma once

#include "mesh/StlFile.hpp"
#include "sim/Simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace dem {

class Dict;

/// What a wall type's reader gets: its entry of 'walls' and what the case knows by then.
struct WallInput {
    const Dict& dict; ///< the wall's entry
    Simulation& sim;  ///< add the wall to sim.walls
    std::string name;
    int material;      ///< the wall's material (its 'material' key, checked)
    double meanRadius; ///< mean particle radius (a drum's critical speed)
    std::filesystem::path caseDir;

    /// The wall's 'motion' block through the motion table (motions/MotionTable.hpp), with the
    /// wall's own reference point and axis; drumRadius > 0 for a drum; ownAxisOnly: the wall may
    /// only turn about its own axis.
    Motion motion(const Vec3& origin, const Vec3& axis, double drumRadius = 0.0,
                  bool ownAxisOnly = false) const;
    /// Adds a mesh wall made of tris under motion: checks the mesh (warnings name triangles;
    /// openByDesign: open edges are meant, as a hopper's outlet), writes it as STL if asked
    /// ('writeStl', relative to the case).
    void addMesh(std::vector<Triangle> tris, const Motion& motion,
                 bool openByDesign = false) const;
};

using WallReader = void (*)(const WallInput&);

struct WallType {
    const char* name;
    WallReader read;
};

/// The registry, in the order the error messages list it.
const std::vector<WallType>& wallTypeTable();

/// Reads the case's 'walls' list (if any) into sim.walls through the table.
void readWalls(const Dict& root, Simulation& sim, double meanRadius,
               const std::filesystem::path& caseDir);

} // namespace dem
