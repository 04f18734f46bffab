#include "functions/TrackParticles.hpp"

#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

#include <unordered_map>

namespace dem {

TrackParticlesFunction::TrackParticlesFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d) {
    for (const double id : d.getDoubleList("ids")) {
        if (!(id >= 0) || id != static_cast<double>(static_cast<ParticleId>(id)))
            d.fail("ids", "particle ids are whole numbers >= 0");
        ids_.push_back(static_cast<ParticleId>(id));
    }
    if (ids_.empty()) d.fail("ids", "at least one particle id");
    d.rejectUnknown({"type", "interval", "ids"});
}

void TrackParticlesFunction::start(const Simulation& sim, const std::filesystem::path& caseDir) {
    out_.clear();
    for (const ParticleId id : ids_)
        out_.push_back(openDat(caseDir, sim.time(), "particle_" + std::to_string(id) + ".dat",
                               {"time", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"}));
}

void TrackParticlesFunction::execute(const Simulation& sim) {
    const ParticleStore& p = sim.particles;
    std::unordered_map<ParticleId, std::size_t> index;
    for (std::size_t i = 0; i < p.nOwned(); ++i)
        index.emplace(p.id[i], i);
    for (std::size_t k = 0; k < ids_.size(); ++k) {
        const auto it = index.find(ids_[k]);
        if (it == index.end()) continue;
        const std::size_t i = it->second;
        std::ofstream& o = out_[k];
        o << sim.time();
        for (const Vec3* v : {&p.x[i], &p.v[i], &p.omega[i]})
            o << " " << v->x() << " " << v->y() << " " << v->z();
        o << "\n";
        o.flush();
    }
}

std::unique_ptr<FunctionObject> makeTrackParticlesFunction(const std::string& name, const Dict& d) {
    return std::make_unique<TrackParticlesFunction>(name, d);
}

} // namespace dem
