// postProcessing/<name>/<startTime>/ (function object `partition`): a screen's partition
// curve from what its outlets took out (PartitionCurve.hpp) - the oversize leaves over the
// deck's end, the undersize through it.
//   functions: {screen: {type: partition, interval: 1, oversize: [overflow],
//               undersize: [underflow], sizeClasses: [0.002, 0.003, 0.004, 0.005, 0.006],
//               aperture: 0.004}}
// Each particle an oversize or undersize outlet removes after timeStart is booked by its
// volume-equivalent diameter. Outputs, rewritten atomically at every record:
//   partition.dat  per size class: dMiddle, the mass to each product, the partition to the
//                  oversize and Whiten's fitted curve there;
//   summary.dat    d25, d50, d75, Ep, imperfection Ep/d50; Whiten's alpha, d50c, C and
//                  misfit; and with `aperture`, the efficiencies against it: the undersize
//                  recovery (feed finer than the aperture that went through), the oversize
//                  recovery (feed coarser that stayed on), and their product (Taggart).
//   partitionSeries.dat  a line per record: the mass in each product, d50 and Ep so far.
#include "core/Error.hpp"
#include "functions/FunctionObject.hpp"
#include "functions/PartitionCurve.hpp"
#include "functions/SizeClasses.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <cmath>
#include <sstream>

namespace dem {

namespace {

class PartitionFunction final : public FunctionObject {
  public:
    PartitionFunction(const std::string& name, const Dict& d)
        : FunctionObject(name, d), classes_(SizeClasses::read(d, "sizeClasses")) {
        if (classes_.count() < 4)
            d.fail("sizeClasses", "at least three diameters (m, ascending) cutting the sizes");
        overNames_ = d.getStringList("oversize");
        underNames_ = d.getStringList("undersize");
        aperture_ = d.getPositive("aperture", INFINITY);
        timeStart_ = d.getNonNegative("timeStart", 0.0);
        d.rejectUnknown(
            {"type", "interval", "timeStart", "oversize", "undersize", "sizeClasses", "aperture"});
    }

    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        over_.clear(), under_.clear();
        for (const std::string& n : overNames_)
            over_.push_back(&exchangeNamed(sim, n));
        for (const std::string& n : underNames_)
            under_.push_back(&exchangeNamed(sim, n));
        dir_ = outputDir(caseDir, sim.time());
        series_ = openDat(caseDir, sim.time(), "partitionSeries.dat",
                          {"time", "oversizeMass", "undersizeMass", "d50", "Ep"});
        curve_ = PartitionCurve{};
        for (int k = 0; k < classes_.count(); ++k)
            curve_.size.push_back(classMiddle(k));
        curve_.over.assign(curve_.size.size(), 0.0);
        curve_.under.assign(curve_.size.size(), 0.0);
        fineOver_ = fineUnder_ = coarseOver_ = coarseUnder_ = 0.0;
    }

  protected:
    void everyStep(const Simulation& sim) override {
        if (sim.time() < timeStart_ - 0.5 * sim.dt) return;
        for (const ParticleExchange* e : over_)
            for (const ExchangedParticle& x : e->exchanged())
                book(x, true);
        for (const ParticleExchange* e : under_)
            for (const ExchangedParticle& x : e->exchanged())
                book(x, false);
    }
    void execute(const Simulation& sim) override {
        double overMass = 0.0, underMass = 0.0;
        for (std::size_t k = 0; k < curve_.size.size(); ++k)
            overMass += curve_.over[k], underMass += curve_.under[k];
        const double d25 = curve_.sizeAt(0.25), d50 = curve_.sizeAt(0.5), d75 = curve_.sizeAt(0.75);
        const double ep = 0.5 * (d75 - d25);
        series_ << sim.time() << " " << overMass << " " << underMass << " " << d50 << " " << ep
                << "\n";
        series_.flush();
        if (!series_) throw RunError("cannot write " + (dir_ / "partitionSeries.dat").string());

        const WhitenCurve w = fitWhiten(curve_);
        std::ostringstream p;
        p.precision(10);
        p << "# class dMiddle oversizeMass undersizeMass partition whiten\n";
        for (std::size_t k = 0; k < curve_.size.size(); ++k)
            p << classes_.label(static_cast<int>(k)) << " " << curve_.size[k] << " "
              << curve_.over[k] << " " << curve_.under[k] << " " << curve_.partition(k) << " "
              << (w.fitted ? w.partition(curve_.size[k]) : NAN) << "\n";
        writeFileAtomically(dir_ / "partition.dat", p.str());

        const double fine = fineOver_ + fineUnder_, coarse = coarseOver_ + coarseUnder_;
        const double eu = fine > 0 ? fineUnder_ / fine : NAN;
        const double eo = coarse > 0 ? coarseOver_ / coarse : NAN;
        std::ostringstream s;
        s.precision(10);
        s << "# d25 d50 d75 Ep imperfection whitenAlpha whitenD50c whitenC whitenRms "
             "undersizeRecovery oversizeRecovery efficiency\n"
          << d25 << " " << d50 << " " << d75 << " " << ep << " " << ep / d50 << " "
          << (w.fitted ? w.alpha : NAN) << " " << (w.fitted ? w.d50c : NAN) << " "
          << (w.fitted ? w.c : NAN) << " " << (w.fitted ? w.rms : NAN) << " " << eu << " " << eo
          << " " << eu * eo << "\n";
        writeFileAtomically(dir_ / "summary.dat", s.str());
    }

  private:
    void book(const ExchangedParticle& x, bool over) {
        const auto k = static_cast<std::size_t>(classes_.classOf(x.diameter));
        (over ? curve_.over : curve_.under)[k] += x.mass;
        if (x.diameter < aperture_)
            (over ? fineOver_ : fineUnder_) += x.mass;
        else
            (over ? coarseOver_ : coarseUnder_) += x.mass;
    }
    /// the open classes' representative sizes: half a neighbouring class's width beyond
    double classMiddle(int k) const {
        const std::vector<double>& e = classes_.edges;
        if (k == 0) return e[0] - 0.5 * (e[1] - e[0]);
        if (k == classes_.count() - 1) return e.back() + 0.5 * (e.back() - e[e.size() - 2]);
        return 0.5 * (e[static_cast<std::size_t>(k - 1)] + e[static_cast<std::size_t>(k)]);
    }

    SizeClasses classes_;
    std::vector<std::string> overNames_, underNames_;
    double aperture_ = INFINITY, timeStart_ = 0.0;
    std::vector<const ParticleExchange*> over_, under_;
    std::filesystem::path dir_;
    std::ofstream series_;
    PartitionCurve curve_;
    double fineOver_ = 0, fineUnder_ = 0, coarseOver_ = 0, coarseUnder_ = 0;
};

} // namespace

std::unique_ptr<FunctionObject> makePartitionFunction(const std::string& name, const Dict& d) {
    return std::make_unique<PartitionFunction>(name, d);
}

} // namespace dem
