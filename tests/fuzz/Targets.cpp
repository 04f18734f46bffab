#include "FuzzSupport.hpp"
#include "FuzzTargets.hpp"

#include "case/Case.hpp"
#include "creation/ParticleCreation.hpp"
#include "geometry/ChuteGeometry.hpp"
#include "mesh/StlFile.hpp"
#include "mesh/TriangleMesh.hpp"
#include "motions/TableMotion.hpp"
#include "output/Restart.hpp"
#include "walls/MeshWall.hpp"

#include <cstdlib>
#include <memory>

namespace fs = std::filesystem;

namespace demfuzz {

namespace {

/// A fuzzed case may ask for as many particles and wall triangles as the budgets allow; a
/// hundred particles and 2,000 triangles keep an execution in milliseconds (set before the
/// first case is read; a larger ask meets the budgets' own checks).
void limitParticles() {
    setenv("DEM_MAX_PARTICLES", "100", 0);
    setenv("DEM_MAX_TRIANGLES", "2000", 0);
}

/// A scratch folder holding a copy of tests/fuzz/<from>.
fs::path stagedCopy(const char* from) {
    const fs::path dir = scratchDir() / from;
    fs::create_directories(dir);
    fs::copy(sourceDir() / from, dir,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return dir;
}

void stepSome(dem::Simulation& sim, int steps) {
    for (int k = 0; k < steps; ++k)
        sim.step();
}

} // namespace

int caseFile(const std::uint8_t* data, std::size_t size) {
    static const fs::path dir = (limitParticles(), stagedCopy("caseFiles"));
    writeInput(dir, "dem.yaml", data, size);
    expectCleanRefusal("caseFile", [&] {
        std::unique_ptr<dem::Case> c = dem::loadCase(dir);
        stepSome(c->sim, 2);
    });
    return 0;
}

int stlFile(const std::uint8_t* data, std::size_t size) {
    const fs::path file = writeInput(scratchDir(), "wall.stl", data, size);
    expectCleanRefusal("stlFile", [&] {
        dem::TriangleMesh mesh(dem::readStl(file));
        (void)mesh.check();
        dem::MeshWall wall("fuzzed", 0, dem::Motion{}, std::move(mesh));
    });
    return 0;
}

int numberTable(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const int kind = data[0] % 3;
    const fs::path file = writeInput(scratchDir(), "table.txt", data + 1, size - 1);
    expectCleanRefusal("numberTable", [&] {
        if (kind == 0) {
            dem::ParticleStore p;
            dem::readParticleFile(p, file.string(), 0, 2500.0);
        } else if (kind == 1) {
            const auto z = dem::readHeightGrid(file);
            (void)dem::terrainTriangles(z, 0.0, 0.0, 0.1, 0.1);
        } else {
            const dem::Motion m =
                dem::tableMotion(dem::Vec3::Zero(), dem::Vec3::UnitZ(), dem::readMotionRows(file));
            for (double t : {-1.0, 0.0, 0.5, 1e3})
                (void)m.law->displacementRate(t), (void)m.law->angularSpeed(t);
        }
    });
    return 0;
}

int restartFile(const std::uint8_t* data, std::size_t size) {
    static const fs::path dir = (limitParticles(), stagedCopy("restartCase"));
    static std::unique_ptr<dem::Case> c = dem::loadCase(dir);
    const fs::path file = writeInput(dir, "fuzzed_restart.bin", data, size);
    expectCleanRefusal("restartFile", [&] {
        dem::RestartExtras extras;
        dem::readRestart(file, c->sim, extras);
        stepSome(c->sim, 2);
    });
    return 0;
}

const std::vector<NamedTarget>& targets() {
    static const std::vector<NamedTarget> all = {{"caseFile", caseFile},
                                                 {"stlFile", stlFile},
                                                 {"numberTable", numberTable},
                                                 {"restartFile", restartFile}};
    return all;
}

} // namespace demfuzz
