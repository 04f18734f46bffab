// postProcessing/<name>/<startTime>/ (function object `residenceTime`): how long particles take
// from where they enter to where they leave - a mill's or a kiln's residence time distribution,
// a chute's or a screen's transit time.
//   functions: {rtd: {type: residenceTime, interval: 0.1, from: {inlet: feed},
//                     to: {outlet: discharge}, bins: 40}}
// from: {inlet: <name>} (each particle the inlet creates, timed from its creation) or
//       {region: {type: box, ...}, time: t0} (the particles inside the region at t0);
// to:   {outlet: <name>} or {outlet: [<name>, ...]} (timed at its removal by any of them) or
//       {plane: {point, normal, radius}} (at the
//       first crossing along the normal).
// Particles that entered before this run started (a restart) are not timed: a study of
// residence times runs from its start, or times a region's contents from a time in the run.
// Outputs: residenceTime.dat (time, entered, left, inside, mean, variance so far), and, at
// each record, rewritten whole: rtd.dat (E(t) and F(t) of those that left) and summary.dat
// (count, mean, variance, sigma_theta^2, closed-vessel Peclet number and dispersion number
// D/(u L) = 1/Pe; ResidenceStatistics.hpp).
#include "core/Error.hpp"
#include "creation/Region.hpp"
#include "functions/FunctionObject.hpp"
#include "functions/PlaneCrossings.hpp"
#include "functions/ResidenceStatistics.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace dem {

namespace {

class ResidenceTimeFunction final : public FunctionObject {
  public:
    ResidenceTimeFunction(const std::string& name, const Dict& d) : FunctionObject(name, d) {
        const Dict from = d.sub("from");
        from.requireOneOf({"inlet", "region"}, "an inlet's name, or a region and a time");
        if (from.has("inlet")) {
            inlet_ = from.getString("inlet");
            from.rejectUnknown({"inlet"});
        } else {
            region_ = std::make_unique<Region>(Region::read(from.sub("region")));
            regionTime_ = from.getNonNegative("time", 0.0);
            from.rejectUnknown({"region", "time"});
        }
        const Dict to = d.sub("to");
        to.requireOneOf({"outlet", "plane"}, "an outlet's name (or a list of them), or a plane");
        if (to.has("outlet")) {
            outlets_ = to.isList("outlet") ? to.getStringList("outlet")
                                           : std::vector<std::string>{to.getString("outlet")};
            to.rejectUnknown({"outlet"});
        } else {
            plane_ = std::make_unique<PlaneCrossings>(SamplingPlane::read(to.sub("plane")));
            to.rejectUnknown({"plane"});
        }
        const long b = d.getInt("bins", 40);
        if (b < 1 || b > 100000) d.fail("bins", "a whole number from 1 to 100000");
        bins_ = static_cast<int>(b);
        d.rejectUnknown({"type", "interval", "from", "to", "bins"});
    }

    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        inletRef_ = inlet_.empty() ? nullptr : &exchangeNamed(sim, inlet_);
        outletRefs_.clear();
        for (const std::string& o : outlets_)
            outletRefs_.push_back(&exchangeNamed(sim, o));
        dir_ = outputDir(caseDir, sim.time());
        series_ = openDat(caseDir, sim.time(), "residenceTime.dat",
                          {"time", "entered", "left", "inside", "mean", "variance"});
        entered_.clear();
        times_.clear();
        tagged_ = false;
        count_ = 0.0;
        if (plane_) {
            found_.clear();
            plane_->update(sim.particles, found_);
        }
        tagRegion(sim);
    }

    void end(const Simulation& sim) override {
        FunctionObject::end(sim);
        writeDistribution();
    }

  protected:
    void everyStep(const Simulation& sim) override {
        const double t = sim.time();
        if (inletRef_)
            for (const ExchangedParticle& e : inletRef_->exchanged())
                if (entered_.emplace(e.id, t).second) count_ += 1.0;
        tagRegion(sim);
        if (!outletRefs_.empty()) {
            for (const ParticleExchange* o : outletRefs_)
                for (const ExchangedParticle& e : o->exchanged())
                    leave(e.id, t);
        } else {
            found_.clear();
            plane_->update(sim.particles, found_);
            for (const auto& c : found_)
                if (c.direction > 0) leave(sim.particles.id[c.index], t);
        }
    }
    void execute(const Simulation& sim) override {
        const ResidenceStatistics s = residenceStatistics(times_);
        series_ << sim.time() << " " << count_ << " " << times_.size() << " " << entered_.size()
                << " " << s.mean << " " << s.variance << "\n";
        series_.flush();
        if (interval_ > 0.0) writeDistribution();
    }

  private:
    void tagRegion(const Simulation& sim) {
        if (!region_ || tagged_ || sim.time() < regionTime_ - 0.5 * sim.dt) return;
        const ParticleStore& p = sim.particles;
        for (std::size_t k = 0; k < p.nOwned(); ++k)
            if (region_->fits(p.x[k], 0.0) && entered_.emplace(p.id[k], sim.time()).second)
                count_ += 1.0;
        tagged_ = true;
    }
    void leave(ParticleId id, double t) {
        const auto it = entered_.find(id);
        if (it == entered_.end()) return;
        times_.push_back(t - it->second);
        entered_.erase(it);
    }
    void writeDistribution() {
        const ResidenceStatistics s = residenceStatistics(times_);
        std::ostringstream sum;
        sum.precision(10);
        sum << "# count mean variance sigma2Theta peclet dispersionNumber shortest longest\n"
            << s.count << " " << s.mean << " " << s.variance << " " << s.sigma2Theta << " "
            << s.peclet << " " << (s.peclet > 0.0 ? 1.0 / s.peclet : INFINITY) << " " << s.shortest
            << " " << s.longest << "\n";
        writeFileAtomically(dir_ / "summary.dat", sum.str());
        const ResidenceHistogram h = residenceHistogram(times_, bins_);
        std::ostringstream r;
        r.precision(10);
        r << "# time E F\n";
        for (std::size_t b = 0; b < h.middle.size(); ++b)
            r << h.middle[b] << " " << h.e[b] << " " << h.f[b] << "\n";
        writeFileAtomically(dir_ / "rtd.dat", r.str());
    }

    std::string inlet_;
    std::vector<std::string> outlets_;
    std::unique_ptr<Region> region_;
    double regionTime_ = 0.0;
    std::unique_ptr<PlaneCrossings> plane_;
    int bins_ = 40;

    const ParticleExchange* inletRef_ = nullptr;
    std::vector<const ParticleExchange*> outletRefs_;
    std::filesystem::path dir_;
    std::ofstream series_;
    std::unordered_map<ParticleId, double> entered_; ///< id -> entry time, still inside
    std::vector<double> times_;                      ///< of those that left, s
    std::vector<PlaneCrossings::Crossing> found_;
    bool tagged_ = false;
    double count_ = 0.0; ///< entered so far
};

} // namespace

std::unique_ptr<FunctionObject> makeResidenceTimeFunction(const std::string& name, const Dict& d) {
    return std::make_unique<ResidenceTimeFunction>(name, d);
}

} // namespace dem
