#include "functions/FunctionObject.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <iomanip>

namespace dem {

namespace fs = std::filesystem;

FunctionObject::FunctionObject(std::string name, const Dict& d) : name_(std::move(name)) {
    interval_ = d.getNonNegative("interval", 0.0);
}

void FunctionObject::maybeExecute(const Simulation& sim, bool force) {
    const double t = sim.time();
    if (t == lastTime_) return;
    if (!force) everyStep(sim);
    if (force || interval_ <= 0.0 || t >= lastTime_ + interval_ * (1.0 - 1e-9)) {
        execute(sim);
        lastTime_ = t;
    }
}

std::size_t FunctionObject::wallNamed(const Simulation& sim, const std::string& wall) const {
    for (std::size_t w = 0; w < sim.walls.size(); ++w)
        if (sim.walls[w]->name() == wall) return w;
    throw CaseError("function '" + name_ + "': no wall named '" + wall + "'");
}

std::ofstream FunctionObject::openDat(const fs::path& caseDir, double startTime,
                                      const std::string& file,
                                      const std::vector<std::string>& columns) {
    const fs::path dir = caseDir / "postProcessing" / name_ / timeName(startTime);
    fs::create_directories(dir);
    std::ofstream out(dir / file, std::ios::trunc);
    if (!out) throw RunError("cannot write " + (dir / file).string());
    out << "#";
    for (const auto& c : columns)
        out << " " << c;
    out << "\n";
    out << std::setprecision(10);
    return out;
}

} // namespace dem
