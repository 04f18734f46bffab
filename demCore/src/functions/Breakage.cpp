// postProcessing/<name>/<startTime>/ (function object `breakage`): how often the collisions of
// a mill or a crusher would break its ore, by the JK drop-weight model (JkBreakage.hpp) - a
// prediction: the grains are not replaced by their progeny.
//   functions: {breakage: {type: breakage, interval: 0.5, materials: [ore], A: 52.3, b: 0.86,
//               minEnergy: 0.01, sizeClasses: [0.01, 0.02, 0.04], energy: impact}}
// Each collision of a particle of a breakable material (`materials`; all particle materials if
// not given) is booked when it ends (sim/CollisionTracker.hpp) with its specific energy
//   Ecs = share x E / m   (kWh/t),
// E its impact energy (1/2 m* v_n^2 at first touch; `energy: dissipated` takes what it
// dissipated over its life instead), the particle's share as JkBreakage.hpp gives it, m its
// mass. A collision with Ecs >= minEnergy (kWh/t, default 0) is a breakage event.
// Outputs: breakage.dat, a line per interval (events, their rate per second, mean Ecs and t10,
// and the progeny rate: the mass per second broken below a tenth of its size, sum of
// m t10/100 over the events); classes.dat, rewritten atomically at every record, the same per
// size class of the struck particle over the window from timeStart.
#include "core/Error.hpp"
#include "functions/FunctionObject.hpp"
#include "functions/JkBreakage.hpp"
#include "functions/SizeClasses.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/ContactEvents.hpp"
#include "sim/Simulation.hpp"

#include <sstream>

namespace dem {

namespace {

struct Tally {
    double impacts = 0, events = 0, ecs = 0, t10 = 0, progeny = 0;
    void add(double e, double t, double m) {
        events += 1, ecs += e, t10 += t, progeny += m * t / 100.0;
    }
};

class BreakageFunction final : public FunctionObject, public ContactObserver {
  public:
    BreakageFunction(const std::string& name, const Dict& d)
        : FunctionObject(name, d), classes_(SizeClasses::read(d, "sizeClasses")) {
        model_.A = d.getInRange("A", 0.0, 100.0);
        model_.b = d.getPositive("b");
        minEnergy_ = d.getNonNegative("minEnergy", 0.0);
        timeStart_ = d.getNonNegative("timeStart", 0.0);
        dissipated_ = d.getChoice("energy", {"impact", "dissipated"}, "impact") == "dissipated";
        if (d.has("materials")) materialNames_ = d.getStringList("materials");
        d.rejectUnknown({"type", "interval", "timeStart", "A", "b", "minEnergy", "energy",
                         "materials", "sizeClasses"});
    }

    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        breakable_.assign(sim.materials.size(), materialNames_.empty());
        for (const std::string& m : materialNames_)
            breakable_[static_cast<std::size_t>(materialNamed(sim, m))] = true;
        for (std::size_t m = 0; m < sim.materials.size(); ++m)
            if (!(sim.materials[m].density > 0.0)) breakable_[m] = false; // walls
        modulus_.clear();
        for (const Material& m : sim.materials)
            modulus_.push_back(m.youngsModulus > 0.0
                                   ? m.youngsModulus / (1.0 - m.poissonRatio * m.poissonRatio)
                                   : 0.0);
        dir_ = outputDir(caseDir, sim.time());
        out_ = openDat(caseDir, sim.time(), "breakage.dat",
                       {"time", "events", "rate", "meanEcs", "meanT10", "progenyRate"});
        window_.assign(static_cast<std::size_t>(classes_.count()), Tally{});
        line_ = Tally{};
        windowStart_ = std::max(timeStart_, sim.time());
        lineStart_ = sim.time();
    }
    ContactObserver* contactObserver() override { return this; }
    bool wantsCollisions() const override { return true; }
    void collisionsEnded(const Simulation& sim, const std::vector<Collision>& ended) override {
        for (const Collision& c : ended) {
            if (c.start < windowStart_ - 0.5 * sim.dt) continue;
            const double e = dissipated_ ? c.dissipated() : c.impactEnergy();
            const double shareI =
                c.wall >= 0 ? 1.0
                            : energyShare(modulus_[static_cast<std::size_t>(c.materialI)],
                                          modulus_[static_cast<std::size_t>(c.materialJ)]);
            book(c.materialI, c.massI, c.diameterI, shareI * e);
            if (c.wall < 0) book(c.materialJ, c.massJ, c.diameterJ, (1.0 - shareI) * e);
        }
    }

  protected:
    void execute(const Simulation& sim) override {
        const double span = sim.time() - lineStart_;
        const double n = line_.events;
        out_ << sim.time() << " " << n << " " << (span > 0 ? n / span : 0.0) << " "
             << (n > 0 ? line_.ecs / n : 0.0) << " " << (n > 0 ? line_.t10 / n : 0.0) << " "
             << (span > 0 ? line_.progeny / span : 0.0) << "\n";
        out_.flush();
        if (!out_) throw RunError("cannot write " + (dir_ / "breakage.dat").string());
        line_ = Tally{};
        lineStart_ = sim.time();
        const double window = sim.time() - windowStart_;
        std::ostringstream s;
        s.precision(10);
        s << "# per size class of the struck particle, from t = " << windowStart_ << " to "
          << sim.time() << " s (A " << model_.A << " %, b " << model_.b
          << " t/kWh, events: Ecs >= " << minEnergy_ << " kWh/t)\n"
          << "# class dMiddle impacts events eventRate meanEcs meanT10 progenyRate\n";
        for (int k = 0; k < classes_.count(); ++k) {
            const Tally& t = window_[static_cast<std::size_t>(k)];
            s << classes_.label(k) << " " << classes_.middle(k) << " " << t.impacts << " "
              << t.events << " " << (window > 0 ? t.events / window : 0.0) << " "
              << (t.events > 0 ? t.ecs / t.events : 0.0) << " "
              << (t.events > 0 ? t.t10 / t.events : 0.0) << " "
              << (window > 0 ? t.progeny / window : 0.0) << "\n";
        }
        writeFileAtomically(dir_ / "classes.dat", s.str());
    }

  private:
    void book(int material, double mass, double diameter, double energy) {
        if (!breakable_[static_cast<std::size_t>(material)] || !(mass > 0.0)) return;
        Tally& w = window_[static_cast<std::size_t>(classes_.classOf(diameter))];
        w.impacts += 1;
        const double ecs = energy / mass / kJoulePerKgPerKWhPerTonne;
        if (ecs < minEnergy_) return;
        const double t10 = model_.t10(ecs);
        w.add(ecs, t10, mass);
        line_.add(ecs, t10, mass);
    }

    SizeClasses classes_;
    JkBreakage model_;
    double minEnergy_ = 0.0, timeStart_ = 0.0;
    bool dissipated_ = false;
    std::vector<std::string> materialNames_;

    std::vector<bool> breakable_;
    std::vector<double> modulus_;
    std::filesystem::path dir_;
    std::ofstream out_;
    std::vector<Tally> window_;
    Tally line_;
    double windowStart_ = 0.0, lineStart_ = 0.0;
};

} // namespace

std::unique_ptr<FunctionObject> makeBreakageFunction(const std::string& name, const Dict& d) {
    return std::make_unique<BreakageFunction>(name, d);
}

} // namespace dem
