#include "functions/FunctionObject.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/ParticleExchange.hpp"
#include "sim/Simulation.hpp"
#include "walls/MeshWall.hpp"

#include <cerrno>
#include <cstring>
#include <iomanip>

namespace dem {

namespace fs = std::filesystem;

FunctionObject::FunctionObject(std::string name, const Dict& d) : name_(std::move(name)) {
    interval_ = d.getNonNegative("interval", 0.0);
}

template <class F> void FunctionObject::checkingRecords(F&& what) {
    try {
        what();
    } catch (const std::ios_base::failure&) {
        // the failed write(2) set errno; the stream's own error code only says "iostream error"
        const int err = errno;
        throw WriteError("function '" + name_ + "': cannot write its records in " +
                         datDir_.string() + ": " + (err ? std::strerror(err) : "the write failed") +
                         " (a full disk or a file-size limit)");
    }
}

void FunctionObject::maybeExecute(const Simulation& sim, bool force) {
    const double t = sim.time();
    if (t == lastTime_) return;
    if (!force) everyStep(sim);
    if (force || interval_ <= 0.0 || t >= lastTime_ + interval_ * (1.0 - 1e-9)) {
        checkingRecords([&] { execute(sim); });
        lastTime_ = t;
    }
}

void FunctionObject::finish(const Simulation& sim) {
    checkingRecords([&] { end(sim); });
}

std::size_t FunctionObject::wallNamed(const Simulation& sim, const std::string& wall) const {
    for (std::size_t w = 0; w < sim.walls.size(); ++w)
        if (sim.walls[w]->name() == wall) return w;
    throw CaseError("function '" + name_ + "': no wall named '" + wall + "'");
}

std::vector<std::size_t> FunctionObject::meshWallsNamed(const Simulation& sim,
                                                        const std::vector<std::string>& names,
                                                        const std::string& what) const {
    // "name (kind), ..." of every wall (a generated mesh is of kind mesh too): no list of the
    // wall types that make meshes is kept here to go stale
    std::string all;
    for (const auto& w : sim.walls)
        all += (all.empty() ? "" : ", ") + w->name() + " (" + w->kind() + ")";
    if (all.empty()) all = "none";
    std::vector<std::size_t> chosen;
    if (names.empty()) {
        for (std::size_t w = 0; w < sim.walls.size(); ++w)
            if (dynamic_cast<const MeshWall*>(sim.walls[w].get())) chosen.push_back(w);
        if (chosen.empty())
            throw CaseError("function '" + name_ + "': no triangle-mesh wall for " + what +
                            " (this case's walls: " + all + ")");
        return chosen;
    }
    for (const std::string& n : names) {
        const std::size_t w = wallNamed(sim, n);
        if (!dynamic_cast<const MeshWall*>(sim.walls[w].get()))
            throw CaseError("function '" + name_ + "': wall '" + n + "' is a " +
                            sim.walls[w]->kind() + " wall; " + what +
                            " needs a triangle-mesh wall (this case's walls: " + all + ")");
        chosen.push_back(w);
    }
    return chosen;
}

const ParticleExchange& FunctionObject::exchangeNamed(const Simulation& sim,
                                                      const std::string& exchange) const {
    std::string known;
    for (const auto& e : sim.exchanges) {
        if (e->name() == exchange) return *e;
        known += (known.empty() ? "" : ", ") + e->name();
    }
    throw CaseError("function '" + name_ + "': no inlet or outlet named '" + exchange +
                    "' (the case has: " + (known.empty() ? "none" : known) + ")");
}

int FunctionObject::materialNamed(const Simulation& sim, const std::string& material) const {
    std::string known;
    for (std::size_t m = 0; m < sim.materials.size(); ++m) {
        if (sim.materials[m].name == material) return static_cast<int>(m);
        known += (known.empty() ? "" : ", ") + sim.materials[m].name;
    }
    throw CaseError("function '" + name_ + "': no material named '" + material +
                    "' (the case has: " + known + ")");
}

fs::path FunctionObject::outputDir(const fs::path& caseDir, double startTime) const {
    const fs::path dir = caseDir / "postProcessing" / name_ / timeName(startTime);
    fs::create_directories(dir);
    return dir;
}

std::ofstream FunctionObject::openDat(const fs::path& caseDir, double startTime,
                                      const std::string& file,
                                      const std::vector<std::string>& columns) {
    const fs::path dir = outputDir(caseDir, startTime);
    std::ofstream out(dir / file, std::ios::trunc);
    if (!out)
        throw WriteError("cannot write " + (dir / file).string() + ": " + std::strerror(errno));
    datDir_ = dir;
    out.exceptions(std::ios::badbit);
    out << "#";
    for (const auto& c : columns)
        out << " " << c;
    out << "\n";
    out << std::setprecision(10);
    return out;
}

} // namespace dem
