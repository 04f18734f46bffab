#include "functions/WallForces.hpp"

#include "core/Error.hpp"
#include "io/Dict.hpp"
#include "sim/Simulation.hpp"

namespace dem {

WallForcesFunction::WallForcesFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d) {
    if (d.has("walls")) names_ = d.getStringList("walls");
    d.rejectUnknown({"type", "interval", "walls"});
}

double WallForcesFunction::wallPower(const Simulation& sim, std::size_t w) {
    const Wall& wall = *sim.walls[w];
    const Motion& m = wall.motion();
    return -(sim.wallForces()[w].dot(m.displacementRateAt(wall.time())) +
             sim.wallTorques()[w].dot(wall.angularVelocity()));
}

void WallForcesFunction::start(const Simulation& sim, const std::filesystem::path& caseDir) {
    walls_.clear();
    if (names_.empty()) {
        for (std::size_t w = 0; w < sim.walls.size(); ++w)
            walls_.push_back(w);
    } else {
        for (const std::string& n : names_)
            walls_.push_back(wallNamed(sim, n));
    }
    out_.clear();
    for (const std::size_t w : walls_)
        out_.push_back(openDat(caseDir, sim.time(), sim.walls[w]->name() + ".dat",
                               {"time", "Fx", "Fy", "Fz", "Tx", "Ty", "Tz", "torqueAxis", "omega",
                                "power", "meanPower", "work"}));
    work_.assign(walls_.size(), 0.0);
    workAtLine_.assign(walls_.size(), 0.0);
    timeAtLine_ = sim.time();
}

void WallForcesFunction::everyStep(const Simulation& sim) {
    for (std::size_t k = 0; k < walls_.size(); ++k)
        work_[k] += sim.dt * wallPower(sim, walls_[k]);
}

void WallForcesFunction::execute(const Simulation& sim) {
    const double span = sim.time() - timeAtLine_;
    for (std::size_t k = 0; k < walls_.size(); ++k) {
        const std::size_t w = walls_[k];
        const Wall& wall = *sim.walls[w];
        const Vec3& F = sim.wallForces()[w];
        const Vec3& T = sim.wallTorques()[w];
        const Motion& m = wall.motion();
        const double meanPower = span > 0.0 ? (work_[k] - workAtLine_[k]) / span : 0.0;
        out_[k] << sim.time() << " " << F.x() << " " << F.y() << " " << F.z() << " " << T.x() << " "
                << T.y() << " " << T.z() << " " << T.dot(m.axis) << " "
                << m.angularSpeedAt(wall.time()) << " " << wallPower(sim, w) << " " << meanPower
                << " " << work_[k] << "\n";
        out_[k].flush();
        workAtLine_[k] = work_[k];
    }
    timeAtLine_ = sim.time();
}

std::unique_ptr<FunctionObject> makeWallForcesFunction(const std::string& name, const Dict& d) {
    return std::make_unique<WallForcesFunction>(name, d);
}

} // namespace dem
