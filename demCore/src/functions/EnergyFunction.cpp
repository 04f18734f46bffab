#include "functions/EnergyFunction.hpp"

#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

namespace dem {

namespace fs = std::filesystem;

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

std::unique_ptr<FunctionObject> makeEnergyFunction(const std::string& name, const Dict& d) {
    return std::make_unique<EnergyFunction>(name, d);
}

} // namespace dem
