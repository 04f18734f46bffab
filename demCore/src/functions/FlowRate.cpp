// postProcessing/<name>/<startTime>/flowRate.dat (function object `flowRate`): the particles
// that crossed a plane (or a disc of it), counted along its normal minus against it - a chute's
// discharge, a hopper's outflow, the feed into a mill's discharge grate.
//   functions: {discharge: {type: flowRate, interval: 0.05, plane: {point: [0, 0, 0.1],
//               normal: [0, 0, -1], radius: 0.05}, sizeClasses: [0.004, 0.006]}}
// Columns: time; the net number and mass that crossed since timeStart; the mass and number
// rates over the last record's interval; the net mass of each particle material and of each
// size class (SizeClasses.hpp) since timeStart.
#include "functions/FunctionObject.hpp"
#include "functions/PlaneCrossings.hpp"
#include "functions/SizeClasses.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

namespace dem {

namespace {

class FlowRateFunction final : public FunctionObject {
  public:
    FlowRateFunction(const std::string& name, const Dict& d)
        : FunctionObject(name, d), crossings_(SamplingPlane::read(d.sub("plane"))),
          classes_(SizeClasses::read(d, "sizeClasses")) {
        timeStart_ = d.getNonNegative("timeStart", 0.0);
        d.rejectUnknown({"type", "interval", "timeStart", "plane", "sizeClasses"});
    }
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        std::vector<std::string> columns = {"time", "count", "mass", "massRate", "numberRate"};
        materials_.clear();
        for (std::size_t m = 0; m < sim.materials.size(); ++m)
            if (sim.materials[m].density > 0.0) {
                materials_.push_back(static_cast<int>(m));
                columns.push_back("mass_" + sim.materials[m].name);
            }
        if (classes_.count() > 1)
            for (int k = 0; k < classes_.count(); ++k)
                columns.push_back("mass_" + classes_.label(k));
        byMaterial_.assign(sim.materials.size(), 0.0);
        byClass_.assign(static_cast<std::size_t>(classes_.count()), 0.0);
        out_ = openDat(caseDir, sim.time(), "flowRate.dat", columns);
        found_.clear(); // the sides of the particles there now: a crossing is from the next step
        crossings_.update(sim.particles, found_);
        lastRecordTime_ = sim.time();
    }

  protected:
    void everyStep(const Simulation& sim) override {
        found_.clear();
        crossings_.update(sim.particles, found_);
        if (sim.time() < timeStart_ * (1.0 - 1e-12)) return;
        const ParticleStore& p = sim.particles;
        for (const auto& c : found_) {
            const double m = c.direction * p.mass[c.index];
            count_ += c.direction;
            mass_ += m;
            byMaterial_[static_cast<std::size_t>(p.type[c.index])] += m;
            byClass_[static_cast<std::size_t>(
                classes_.classOf(2.0 * p.equivalentRadius(c.index)))] += m;
        }
    }
    void execute(const Simulation& sim) override {
        const double span = sim.time() - lastRecordTime_;
        const double massRate = span > 0.0 ? (mass_ - lastMass_) / span : 0.0;
        const double numberRate = span > 0.0 ? (count_ - lastCount_) / span : 0.0;
        out_ << sim.time() << " " << count_ << " " << mass_ << " " << massRate << " " << numberRate;
        for (int m : materials_)
            out_ << " " << byMaterial_[static_cast<std::size_t>(m)];
        if (classes_.count() > 1)
            for (double m : byClass_)
                out_ << " " << m;
        out_ << "\n";
        out_.flush();
        lastRecordTime_ = sim.time();
        lastMass_ = mass_;
        lastCount_ = count_;
    }

  private:
    PlaneCrossings crossings_;
    SizeClasses classes_;
    double timeStart_ = 0.0;
    std::vector<PlaneCrossings::Crossing> found_;
    std::vector<int> materials_; ///< the particle materials (density > 0), as the columns
    std::vector<double> byMaterial_, byClass_;
    double count_ = 0.0, mass_ = 0.0;
    double lastRecordTime_ = 0.0, lastMass_ = 0.0, lastCount_ = 0.0;
    std::ofstream out_;
};

} // namespace

std::unique_ptr<FunctionObject> makeFlowRateFunction(const std::string& name, const Dict& d) {
    return std::make_unique<FlowRateFunction>(name, d);
}

} // namespace dem
