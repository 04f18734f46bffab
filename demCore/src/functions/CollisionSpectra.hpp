// Collision energy spectra (Cleary 2009, section 2: the main output of a mill study): for each
// kind of collision, how often per second collisions with at least a given energy happen.
//
// A collision is one contact from its first step to the last step before it separates
// (sim/CollisionTracker.hpp), booked when it ends. Four energies are taken of each:
//   dissipated  all the energy it took: normal + tangential damping + friction + rolling
//   normal      its normal damping
//   shear       its tangential damping and friction
//   impact      1/2 m* v_n^2 at first touch: the normal approach energy it had to absorb (the
//               energy a breakage model is fed, as Rocky does)
// An enduring contact (a grain resting in the bed, or riding a lifter) counts once, with all the
// energy it took over its life, when it ends; the ones still open at the end of the run are
// counted then. The kinds: each pair of particle materials, and each material with each wall.
//
// Outputs under postProcessing/<name>/<startTime>/, per kind K (e.g. glass-glass,
// glass-wall_drum):
//   K.dat              a line per interval: collisions that ended in it, rate (1/s), the power
//                      they dissipated (W), their mean dissipated, normal, shear, impact energy
//   spectrum_K.dat     rewritten at every interval (atomically): for each bin edge E, collisions
//                      per second with at least E of each energy, over the window from
//                      timeStart (or the run's start) to now
//   histogram_K.dat    the same window: each bin's count and summed energy, per energy
#pragma once

#include "functions/DissipationField.hpp"
#include "functions/EnergySpectrum.hpp"
#include "functions/FunctionObject.hpp"
#include "sim/ContactEvents.hpp"

#include <array>
#include <map>
#include <optional>
#include <tuple>

namespace dem {

class CollisionSpectraFunction final : public FunctionObject, public ContactObserver {
  public:
    CollisionSpectraFunction(const std::string& name, const Dict& d);
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override;
    void end(const Simulation& sim) override;
    ContactObserver* contactObserver() override { return this; }

    bool wantsCollisions() const override { return true; }
    void collisionsEnded(const Simulation& sim, const std::vector<Collision>& ended) override;
    /// with a `field`: each step's contacts are booked in its cells
    void contacts(const Simulation& sim, const std::vector<ContactEvent>& events) override;
    /// the dissipation field, if asked for (tests read it)
    const DissipationField* field() const { return field_ ? &*field_ : nullptr; }

    enum Energy { dissipated, normal, shear, impact, kEnergies };
    static constexpr std::array<const char*, kEnergies> kEnergyNames = {"dissipated", "normal",
                                                                        "shear", "impact"};
    /// One kind of collision and what it has booked since timeStart.
    struct Kind {
        std::string name;
        std::vector<EnergySpectrum> spectrum; ///< one per Energy
        std::ofstream series;
        // since the last line of K.dat
        std::uint64_t lineCount = 0;
        std::array<double, kEnergies> lineSum{};
    };
    /// The kinds seen so far, by name.
    const Kind* kind(const std::string& name) const;

  protected:
    void execute(const Simulation& sim) override;

  private:
    Kind& kindOf(const Simulation& sim, const Collision& c);
    void writeSpectra(const Simulation& sim, const Kind& k) const;
    void writeLine(const Simulation& sim, Kind& k);

    double timeStart_ = 0.0;
    double eMin_ = 1e-12, eMax_ = 1e3;
    int binsPerDecade_ = 10;
    std::filesystem::path caseDir_, dir_;
    double startTime_ = 0.0;
    double windowStart_ = 0.0, lineStart_ = 0.0;
    bool pending_ = false; ///< collisions booked since the last write
    bool ending_ = false;  ///< inside end(): the spectra are written whatever the interval
    std::optional<DissipationField> field_;
    double fieldStart_ = 0.0; ///< the start of the field's current record
    /// (material i, material j or -1, wall or -1) -> the kind
    std::map<std::tuple<int, int, int>, Kind> kinds_;
};

} // namespace dem
