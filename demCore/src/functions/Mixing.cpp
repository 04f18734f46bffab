// postProcessing/<name>/<startTime>/mixing.dat (function object `mixing`): how well two kinds of
// particle are mixed over sampling cells (MixingIndex.hpp: Lacey's index and Danckwerts'
// intensity), over time - a drum's or a mixer's mixing, a heap's or a chute's segregation.
//   functions: {mix: {type: mixing, interval: 0.1, property: label,
//                     label: {point: [0, 0, 0], normal: [1, 0, 0]},
//                     cells: {type: cylinder, ...}, minParticles: 10}}
// The tracer, by `property`:
//   material  the particles of material `tracer`;
//   size      those smaller than `split` (a diameter, m) - then the columns also give the
//             segregation index S = (h_large - h_small) / h_all, the mean heights of the two
//             along `up` (default against gravity, else +z) measured from the lowest centre:
//             > 0 with the large on top (the Brazil-nut effect), < 0 with them below;
//   label     those on the side of the plane `label` its normal points to when the function
//             starts (or at labelTime): the classic two-halves drum test.
// At the end fit.dat gives the mixing rate, M = 1 - (1 - M0) exp(-k t) fitted over the records
// with M < 0.9 (MixingIndex.hpp).
#include "functions/FunctionObject.hpp"
#include "functions/MixingIndex.hpp"
#include "functions/PlaneCrossings.hpp"
#include "functions/SamplingGrid.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dem {

namespace {

class MixingFunction final : public FunctionObject {
  public:
    MixingFunction(const std::string& name, const Dict& d)
        : FunctionObject(name, d), grid_(SamplingGrid::read(d.sub("cells"))) {
        const std::string property = d.getChoice("property", {"material", "size", "label"});
        property_ = property == "material" ? Property::material
                    : property == "size"   ? Property::size
                                           : Property::label;
        std::vector<std::string> valid = {"type",  "interval",     "property",
                                          "cells", "minParticles", "timeStart"};
        if (property_ == Property::material) {
            tracerName_ = d.getString("tracer");
            valid.push_back("tracer");
        } else if (property_ == Property::size) {
            split_ = d.getPositive("split");
            if (d.has("up")) {
                up_ = d.getVec3("up");
                if (!(up_.norm() > 0.0)) d.fail("up", "a non-zero vector");
                up_.normalize();
                upGiven_ = true;
            }
            valid.insert(valid.end(), {"split", "up"});
        } else {
            label_ = SamplingPlane::read(d.sub("label"));
            labelTime_ = d.getNonNegative("labelTime", 0.0);
            valid.insert(valid.end(), {"label", "labelTime"});
        }
        minParticles_ = d.getNonNegative("minParticles", 10.0);
        timeStart_ = d.getNonNegative("timeStart", 0.0);
        d.rejectUnknown(valid);
    }

    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        if (property_ == Property::material) tracer_ = materialNamed(sim, tracerName_);
        if (property_ == Property::size && !upGiven_)
            up_ = sim.gravity.norm() > 0.0 ? Vec3(-sim.gravity.normalized()) : Vec3::UnitZ();
        dir_ = outputDir(caseDir, sim.time());
        std::vector<std::string> columns = {"time",     "lacey",      "intensity",
                                            "variance", "segregated", "random",
                                            "fraction", "cells",      "particles"};
        if (property_ == Property::size) columns.push_back("segregationIndex");
        out_ = openDat(caseDir, sim.time(), "mixing.dat", columns);
        labels_.clear();
        labelled_ = false;
        times_.clear();
        lacey_.clear();
    }

    void end(const Simulation& sim) override {
        FunctionObject::end(sim);
        const MixingRate r = fitMixingRate(times_, lacey_);
        std::ostringstream s;
        s.precision(10);
        s << "# rate timeConstant m0 points (M = 1 - (1 - m0) exp(-rate t), fitted where M < "
             "0.9)\n"
          << r.rate << " " << (r.rate > 0.0 ? 1.0 / r.rate : INFINITY) << " " << r.m0 << " "
          << r.points << "\n";
        writeFileAtomically(dir_ / "fit.dat", s.str());
    }

  protected:
    void everyStep(const Simulation& sim) override { label(sim); }
    void execute(const Simulation& sim) override {
        label(sim);
        if (sim.time() < timeStart_ - 0.5 * sim.dt) return;
        if (property_ == Property::label && !labelled_) return;
        const ParticleStore& p = sim.particles;
        count_.assign(static_cast<std::size_t>(grid_.cellCount()), 0.0);
        tracer_count_.assign(count_.size(), 0.0);
        inGrid_.clear();
        for (std::size_t k = 0; k < p.nOwned(); ++k) {
            const int c = grid_.cellOf(p.x[k]);
            if (c < 0) continue;
            inGrid_.push_back(k);
            count_[static_cast<std::size_t>(c)] += 1.0;
            if (isTracer(p, k)) tracer_count_[static_cast<std::size_t>(c)] += 1.0;
        }
        const MixingIndex m = mixingIndex(count_, tracer_count_, minParticles_);
        out_ << sim.time() << " " << m.lacey << " " << m.intensity << " " << m.variance << " "
             << m.segregated << " " << m.random << " " << m.fraction << " " << m.cells << " "
             << m.particles;
        if (property_ == Property::size) out_ << " " << segregationIndex(p);
        out_ << "\n";
        out_.flush();
        times_.push_back(sim.time());
        lacey_.push_back(m.lacey);
    }

  private:
    bool isTracer(const ParticleStore& p, std::size_t k) const {
        if (property_ == Property::material) return p.type[k] == tracer_;
        if (property_ == Property::size) return 2.0 * p.equivalentRadius(k) < split_;
        const auto id = static_cast<std::size_t>(p.id[k]);
        return id < labels_.size() && labels_[id] != 0;
    }
    void label(const Simulation& sim) {
        if (property_ != Property::label || labelled_ || sim.time() < labelTime_ - 0.5 * sim.dt)
            return;
        const ParticleStore& p = sim.particles;
        labels_.assign(static_cast<std::size_t>(p.nextId()), 0);
        for (std::size_t k = 0; k < p.nOwned(); ++k)
            labels_[static_cast<std::size_t>(p.id[k])] = label_.side(p.x[k]) > 0.0 ? 1 : 0;
        labelled_ = true;
    }
    /// (h_large - h_small) / h_all of the particles in the grid (inGrid_, as execute found
    /// them), heights from the lowest
    double segregationIndex(const ParticleStore& p) const {
        double lowest = INFINITY;
        for (std::size_t k : inGrid_)
            lowest = std::min(lowest, p.x[k].dot(up_));
        double hs = 0, ns = 0, hl = 0, nl = 0;
        for (std::size_t k : inGrid_) {
            const double h = p.x[k].dot(up_) - lowest;
            if (2.0 * p.equivalentRadius(k) < split_)
                hs += h, ns += 1;
            else
                hl += h, nl += 1;
        }
        if (ns == 0 || nl == 0 || hs + hl <= 0.0) return 0.0;
        return (hl / nl - hs / ns) / ((hs + hl) / (ns + nl));
    }

    SamplingGrid grid_;
    enum class Property { material, size, label };
    Property property_ = Property::material;
    std::string tracerName_;
    int tracer_ = -1;
    double split_ = 0.0;
    Vec3 up_ = Vec3::UnitZ();
    bool upGiven_ = false;
    SamplingPlane label_;
    double labelTime_ = 0.0;
    double minParticles_ = 10.0, timeStart_ = 0.0;

    std::filesystem::path dir_;
    std::ofstream out_;
    std::vector<std::uint8_t> labels_; ///< by id: 1 the tracer
    bool labelled_ = false;
    std::vector<double> count_, tracer_count_;
    std::vector<std::size_t> inGrid_; ///< the particles in the grid at the record
    std::vector<double> times_, lacey_;
};

} // namespace

std::unique_ptr<FunctionObject> makeMixingFunction(const std::string& name, const Dict& d) {
    return std::make_unique<MixingFunction>(name, d);
}

} // namespace dem
