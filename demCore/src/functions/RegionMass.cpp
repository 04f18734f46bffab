// postProcessing/<name>/<startTime>/regionMass.dat (function object `regionMass`): how many
// particles have their centre inside a region, their mass and their mean (mass-weighted)
// velocity - the hold-up of a hopper or a chute, the charge of a mill's toe, what a bin holds.
//   functions: {holdUp: {type: regionMass, interval: 0.01, region: {type: box, min, max}}}
// The region is any of the table's (creation/Region.hpp).
#include "creation/Region.hpp"
#include "functions/FunctionObject.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

namespace dem {

namespace {

class RegionMassFunction final : public FunctionObject {
  public:
    RegionMassFunction(const std::string& name, const Dict& d)
        : FunctionObject(name, d), region_(Region::read(d.sub("region"))) {
        d.rejectUnknown({"type", "interval", "region"});
    }
    void start(const Simulation& sim, const std::filesystem::path& caseDir) override {
        out_ = openDat(caseDir, sim.time(), "regionMass.dat",
                       {"time", "count", "mass", "meanVx", "meanVy", "meanVz"});
    }

  protected:
    void execute(const Simulation& sim) override {
        const ParticleStore& p = sim.particles;
        std::size_t count = 0;
        double mass = 0.0;
        Vec3 momentum = Vec3::Zero();
        for (std::size_t i = 0; i < p.nOwned(); ++i)
            if (region_.fits(p.x[i], 0.0)) {
                ++count;
                mass += p.mass[i];
                momentum += p.mass[i] * p.v[i];
            }
        const Vec3 v = mass > 0.0 ? Vec3(momentum / mass) : Vec3::Zero();
        out_ << sim.time() << " " << count << " " << mass << " " << v.x() << " " << v.y() << " "
             << v.z() << "\n";
        out_.flush();
    }

  private:
    Region region_;
    std::ofstream out_;
};

} // namespace

std::unique_ptr<FunctionObject> makeRegionMassFunction(const std::string& name, const Dict& d) {
    return std::make_unique<RegionMassFunction>(name, d);
}

} // namespace dem
