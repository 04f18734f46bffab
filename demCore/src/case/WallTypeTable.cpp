// The one place that lists the wall types: add a row here for a new one.
#include "case/WallTypeTable.hpp"

#include "case/CaseReaders.hpp"
#include "io/Dict.hpp"
#include "io/DictKeys.hpp"
#include "io/TableChoice.hpp"
#include "mesh/TriangleMesh.hpp"
#include "motions/MotionTable.hpp"
#include "walls/MeshWall.hpp"

#include <iostream>
#include <set>

namespace dem {

void readPlaneWall(const WallInput& in);
void readBoxWall(const WallInput& in);
void readCylinderWall(const WallInput& in);
void readMeshWall(const WallInput& in);
void readMillWall(const WallInput& in);
void readHopperWall(const WallInput& in);
void readScreenDeckWall(const WallInput& in);
void readChuteWall(const WallInput& in);
void readTerrainWall(const WallInput& in);
void readPlateWall(const WallInput& in);

const std::vector<WallType>& wallTypeTable() {
    static const std::vector<WallType> table = {
        {"plane", &readPlaneWall},           {"box", &readBoxWall},
        {"cylinder", &readCylinderWall},     {"mesh", &readMeshWall},
        {"mill", &readMillWall},             {"hopper", &readHopperWall},
        {"screenDeck", &readScreenDeckWall}, {"chute", &readChuteWall},
        {"terrain", &readTerrainWall},
        {"plate", &readPlateWall},
    };
    return table;
}

Motion WallInput::motion(const Vec3& origin, const Vec3& axis, double drumRadius,
                         bool ownAxisOnly) const {
    return readWallMotion(
        MotionInput{dict, origin, axis, drumRadius, meanRadius, sim.gravity, ownAxisOnly, caseDir});
}

void WallInput::addMesh(std::vector<Triangle> tris, const Motion& motion, bool openByDesign) const {
    TriangleMesh mesh(tris);
    MeshReport report = mesh.check();
    if (openByDesign) report.openEdges.clear();
    for (const std::string& line : report.warnings("wall '" + name + "'"))
        std::cerr << "Warning: " << line << "\n";
    if (dict.has("writeStl")) {
        const std::filesystem::path f = casePath(dict, "writeStl", caseDir);
        if (!f.parent_path().empty()) std::filesystem::create_directories(f.parent_path());
        writeStl(f, tris, false, name);
    }
    sim.walls.push_back(std::make_unique<MeshWall>(name, material, motion, std::move(mesh)));
}

void readWalls(const Dict& root, Simulation& sim, double meanRadius,
               const std::filesystem::path& caseDir) {
    if (!root.has("walls")) return;
    std::set<std::string> names;
    for (const Dict& w : root.list("walls")) {
        const std::string name = w.getString("name");
        if (!names.insert(name).second) w.fail("name", "a name not used by another wall");
        const WallType& type = chooseRow(w, "type", wallTypeTable());
        const int mat = materialRef(w, "material", sim);
        type.read(WallInput{w, sim, name, mat, meanRadius, caseDir});
        w.rejectUnknown();
    }
}

} // namespace dem
