#include "functions/CollisionSpectra.hpp"

#include "functions/ContactKinds.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

CollisionSpectraFunction::CollisionSpectraFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d) {
    timeStart_ = d.getNonNegative("timeStart", 0.0);
    if (d.has("energyRange")) {
        const std::vector<double> r = d.getDoubleList("energyRange");
        if (r.size() != 2 || !(r[0] > 0.0) || !(r[1] > r[0]))
            throw CaseError(d.where("energyRange") + ": '" + d.keyPath("energyRange") +
                            "': expected [lowest, highest] energy in J, 0 < lowest < highest");
        eMin_ = r[0];
        eMax_ = r[1];
    }
    const long b = d.getInt("binsPerDecade", 10);
    if (b < 1 || b > 1000)
        throw CaseError(d.where("binsPerDecade") + ": '" + d.keyPath("binsPerDecade") +
                        "': expected a whole number from 1 to 1000");
    binsPerDecade_ = static_cast<int>(b);
    if (d.has("field")) {
        const Dict f = d.sub("field");
        field_.emplace(SamplingGrid::read(f.sub("cells")));
        f.rejectUnknown({"cells"});
        if (!(interval_ > 0.0))
            d.fail("interval", "the time each record of the field averages over, > 0 s");
    }
    d.rejectUnknown({"type", "interval", "timeStart", "energyRange", "binsPerDecade", "field"});
}

void CollisionSpectraFunction::start(const Simulation& sim, const fs::path& caseDir) {
    caseDir_ = caseDir;
    startTime_ = sim.time();
    dir_ = outputDir(caseDir, sim.time());
    kinds_.clear();
    windowStart_ = std::max(timeStart_, sim.time());
    lineStart_ = sim.time();
    pending_ = false;
    fieldStart_ = windowStart_;
}

void CollisionSpectraFunction::contacts(const Simulation& sim,
                                        const std::vector<ContactEvent>& events) {
    if (field_ && sim.time() >= windowStart_ + 0.5 * sim.dt) field_->add(events, sim.dt);
}

CollisionSpectraFunction::Kind& CollisionSpectraFunction::kindOf(const Simulation& sim,
                                                                 const Collision& c) {
    const ContactKindKey key = contactKindKey(c.materialI, c.materialJ, c.wall);
    auto [it, fresh] = kinds_.try_emplace(key);
    Kind& k = it->second;
    if (fresh) {
        k.name = contactKindName(sim, key);
        for (int e = 0; e < kEnergies; ++e)
            k.spectrum.emplace_back(eMin_, eMax_, binsPerDecade_);
        k.series = openDat(caseDir_, startTime_, k.name + ".dat",
                           {"time", "collisions", "rate", "dissipationPower", "meanDissipated",
                            "meanNormal", "meanShear", "meanImpact"});
    }
    return k;
}

void CollisionSpectraFunction::collisionsEnded(const Simulation& sim,
                                               const std::vector<Collision>& ended) {
    for (const Collision& c : ended) {
        if (c.start < windowStart_ - 0.5 * sim.dt) continue; // began before the window
        Kind& k = kindOf(sim, c);
        const std::array<double, kEnergies> e = {
            c.dissipated(), c.normalDamping, c.tangentialDamping + c.friction, c.impactEnergy()};
        for (int q = 0; q < kEnergies; ++q) {
            k.spectrum[static_cast<std::size_t>(q)].add(e[static_cast<std::size_t>(q)]);
            k.lineSum[static_cast<std::size_t>(q)] += e[static_cast<std::size_t>(q)];
        }
        ++k.lineCount;
        pending_ = true;
    }
}

const CollisionSpectraFunction::Kind*
CollisionSpectraFunction::kind(const std::string& name) const {
    for (const auto& [key, k] : kinds_)
        if (k.name == name) return &k;
    return nullptr;
}

void CollisionSpectraFunction::writeLine(const Simulation& sim, Kind& k) {
    const double span = sim.time() - lineStart_;
    const double n = static_cast<double>(k.lineCount);
    auto mean = [&](Energy e) { return k.lineCount ? k.lineSum[e] / n : 0.0; };
    k.series << sim.time() << " " << k.lineCount << " " << (span > 0.0 ? n / span : 0.0) << " "
             << (span > 0.0 ? k.lineSum[dissipated] / span : 0.0) << " " << mean(dissipated) << " "
             << mean(normal) << " " << mean(shear) << " " << mean(impact) << "\n";
    k.series.flush();
    if (!k.series) throw RunError("cannot write " + (dir_ / (k.name + ".dat")).string());
    k.lineCount = 0;
    k.lineSum = {};
}

void CollisionSpectraFunction::writeSpectra(const Simulation& sim, const Kind& k) const {
    const double window = sim.time() - windowStart_;
    const EnergySpectrum& s0 = k.spectrum[0];
    std::ostringstream sp, hist;
    sp << std::setprecision(10);
    hist << std::setprecision(10);
    sp << "# collisions per second with at least energy E (J), from t = " << windowStart_ << " to "
       << sim.time() << " s (" << k.name << ")\n# E";
    hist << "# collisions and their summed energy (J) per bin [E_low, E_high), from t = "
         << windowStart_ << " to " << sim.time() << " s (" << k.name << ")\n# E_low E_high";
    for (const char* e : kEnergyNames) {
        sp << " " << e;
        hist << " " << e << "Count " << e << "Energy";
    }
    sp << "\n";
    hist << "\n";
    for (std::size_t b = 0; b < s0.bins(); ++b) {
        sp << s0.lowerEdge(b);
        hist << s0.lowerEdge(b) << " " << s0.lowerEdge(b + 1);
        for (const EnergySpectrum& s : k.spectrum) {
            sp << " " << (window > 0.0 ? static_cast<double>(s.countAtLeast(b)) / window : 0.0);
            hist << " " << s.count(b) << " " << s.energy(b);
        }
        sp << "\n";
        hist << "\n";
    }
    writeFileAtomically(dir_ / ("spectrum_" + k.name + ".dat"), sp.str());
    writeFileAtomically(dir_ / ("histogram_" + k.name + ".dat"), hist.str());
}

void CollisionSpectraFunction::execute(const Simulation& sim) {
    // with no interval (a line every step) the spectra, synced to disk, only at the end
    const bool spectra = interval_ > 0.0 || ending_;
    for (auto& [key, k] : kinds_) {
        writeLine(sim, k);
        if (spectra) writeSpectra(sim, k);
    }
    lineStart_ = sim.time();
    pending_ = false;
    if (field_ && sim.time() > fieldStart_) {
        field_->write(dir_, name_, sim.time(), sim.time() - fieldStart_);
        fieldStart_ = sim.time();
    }
}

void CollisionSpectraFunction::end(const Simulation& sim) {
    // The collisions still open were closed just before (Simulation::closeCollisions). When the
    // last interval's line fell on this same time, they get a line of their own; without an
    // interval the spectra are due now in any case.
    ending_ = true;
    if (sim.time() != lastTime_)
        FunctionObject::end(sim);
    else if (pending_)
        execute(sim);
    else if (interval_ <= 0.0)
        for (const auto& [key, k] : kinds_)
            writeSpectra(sim, k);
    ending_ = false;
}

std::unique_ptr<FunctionObject> makeCollisionSpectraFunction(const std::string& name,
                                                             const Dict& d) {
    return std::make_unique<CollisionSpectraFunction>(name, d);
}

} // namespace dem
