#include "functions/FunctionObject.hpp"

#include "core/Error.hpp"
#include "functions/HeapAngle.hpp"
#include "functions/TrackParticles.hpp"
#include "functions/WallForces.hpp"
#include "functions/WallStresses.hpp"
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

EnergyFunction::EnergyFunction(const std::string& name, const Dict& d) : FunctionObject(name, d) {}

void EnergyFunction::start(const Simulation& sim, const fs::path& caseDir) {
    out_ = openDat(caseDir, sim.time(), "energy.dat",
                   {"time", "kineticTranslational", "kineticRotational", "potential", "elastic",
                    "total", "dissipNormalDamping", "dissipTangentialDamping", "dissipFriction",
                    "dissipRolling", "wallWork", "balance", "contacts", "wallContacts",
                    "meanOverlapPct", "maxOverlapPct"});
}

void EnergyFunction::execute(const Simulation& sim) {
    const EnergyBudget e = sim.energy();
    const ContactStats& c = sim.contactStats();
    // balance = what is left + what was dissipated - what walls put in, less what inlets
    // brought and plus what outlets took away: constant when the books close
    const double balance =
        e.total() + e.tally.dissipated() - e.tally.wallWork - e.tally.inserted + e.tally.removed;
    out_ << sim.time() << " " << e.translational << " " << e.rotational << " " << e.potential << " "
         << e.elastic << " " << e.total() << " " << e.tally.normalDamping << " "
         << e.tally.tangentialDamping << " " << e.tally.friction << " " << e.tally.rolling << " "
         << e.tally.wallWork << " " << balance << " " << c.contacts << " " << c.wallContacts << " "
         << 100.0 * c.meanOverlap << " " << 100.0 * c.maxOverlap << "\n";
    out_.flush();
}

const std::vector<std::pair<std::string, FunctionObjectFactory>>& functionObjectTable() {
    static const std::vector<std::pair<std::string, FunctionObjectFactory>> table = {
        {"energy", [](const std::string& n,
                      const Dict& d) { return std::make_unique<EnergyFunction>(n, d); }},
        {"heapAngle", [](const std::string& n,
                         const Dict& d) { return std::make_unique<HeapAngleFunction>(n, d); }},
        {"wallForces", [](const std::string& n,
                          const Dict& d) { return std::make_unique<WallForcesFunction>(n, d); }},
        {"trackParticles",
         [](const std::string& n, const Dict& d) {
             return std::make_unique<TrackParticlesFunction>(n, d);
         }},
        {"wallStresses",
         [](const std::string& n, const Dict& d) {
             return std::make_unique<WallStressesFunction>(n, d);
         }},
    };
    return table;
}

std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& name, const Dict& d) {
    std::vector<std::string> names;
    for (const auto& e : functionObjectTable())
        names.push_back(e.first);
    const std::string type = d.getChoice("type", names);
    for (const auto& e : functionObjectTable())
        if (e.first == type) return e.second(name, d);
    return nullptr;
}

} // namespace dem
