#include "functions/WallStresses.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "io/Hdf5File.hpp"
#include "io/XdmfIndex.hpp"
#include "sim/Simulation.hpp"
#include "walls/MeshWall.hpp"

#include <cstdio>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

WallStressesFunction::WallStressesFunction(const std::string& name, const Dict& d)
    : FunctionObject(name, d) {
    if (d.has("walls")) names_ = d.getStringList("walls");
    d.rejectUnknown({"type", "interval", "walls"});
}

void WallStressesFunction::start(const Simulation& sim, const fs::path& caseDir) {
    const std::vector<std::size_t> chosen = meshWallsNamed(sim, names_, "wallStresses");
    dir_ = outputDir(caseDir, sim.time());
    walls_.clear();
    recordBytes_ = 0.0;
    slot_.assign(sim.walls.size(), -1);
    for (const std::size_t w : chosen) {
        const auto& mesh = static_cast<const MeshWall&>(*sim.walls[w]).mesh();
        const std::size_t nt = mesh.nTriangles();
        Tally t;
        t.wall = w;
        t.nVertices = mesh.nVertices();
        for (auto* v :
             {&t.fn, &t.ft, &t.eImpact, &t.eShear, &t.contacts, &t.eImpactAll, &t.eShearAll})
            v->assign(nt, 0.0);
        t.f.assign(3 * nt, 0.0);
        // points (3 doubles), triangles (3 int64), 12 fields of a double a triangle
        recordBytes_ +=
            24.0 * static_cast<double>(mesh.nVertices()) + 120.0 * static_cast<double>(nt);
        slot_[w] = static_cast<int>(walls_.size());
        walls_.push_back(std::move(t));
        // a fresh start: the records of an earlier run in this directory are gone from the index
        writeIndex(walls_.back(), sim.walls[w]->name());
    }
    timeAtRecord_ = sim.time();
}

void WallStressesFunction::contacts(const Simulation& sim,
                                    const std::vector<ContactEvent>& events) {
    if (slot_.empty()) return; // not started
    const double dt = sim.dt;
    for (const ContactEvent& s : events) {
        if (s.wall < 0) continue;
        const int k = slot_[static_cast<std::size_t>(s.wall)];
        if (k < 0) continue;
        Tally& t = walls_[static_cast<std::size_t>(k)];
        const auto e = static_cast<std::size_t>(s.facet);
        const Vec3 force = -s.force; // on the wall
        const double fn = force.dot(s.normal);
        t.fn[e] -= dt * fn;
        t.ft[e] += dt * (force - fn * s.normal).norm();
        for (int c = 0; c < 3; ++c)
            t.f[3 * e + c] += dt * force[c];
        // the rates of dissipation: by the normal dashpot (impact), and by the tangential
        // dashpot and sliding (shear, abrasion), with the step's end velocities
        const double impactPower = -s.normalDamping.dot(s.velocity);
        const double shearPower = -(s.tangentialDamping + s.friction).dot(s.velocity) + s.slip / dt;
        t.eImpact[e] += dt * impactPower;
        t.eShear[e] += dt * shearPower;
        t.eImpactAll[e] += dt * impactPower;
        t.eShearAll[e] += dt * shearPower;
        t.contacts[e] += dt;
    }
}

void WallStressesFunction::execute(const Simulation& sim) {
    const double span = sim.time() - timeAtRecord_;
    if (span <= 0.0) return; // nothing to average yet (the record at the start)
    char stepName[32];
    std::snprintf(stepName, sizeof stepName, "_%010llu.h5",
                  static_cast<unsigned long long>(sim.stepCount()));
    for (Tally& t : walls_) {
        const auto& wall = static_cast<const MeshWall&>(*sim.walls[t.wall]);
        const TriangleMesh& mesh = wall.mesh();
        const std::size_t nt = mesh.nTriangles();
        Fields& out = t.last;
        for (auto* v : {&out.normalStress, &out.shearStress, &out.impactPower, &out.shearPower,
                        &out.impactEnergy, &out.shearEnergy, &out.contacts, &out.area})
            v->assign(nt, 0.0);
        out.traction.assign(3 * nt, 0.0);
        for (std::size_t e = 0; e < nt; ++e) {
            const double a = mesh.area(e);
            out.area[e] = a;
            out.contacts[e] = t.contacts[e] / span;
            if (!(a > 0.0)) continue; // degenerate: never touched
            const double per = 1.0 / (span * a);
            out.normalStress[e] = t.fn[e] * per;
            out.shearStress[e] = t.ft[e] * per;
            for (int c = 0; c < 3; ++c)
                out.traction[3 * e + c] = t.f[3 * e + c] * per;
            out.impactPower[e] = t.eImpact[e] * per;
            out.shearPower[e] = t.eShear[e] * per;
            out.impactEnergy[e] = t.eImpactAll[e] / a;
            out.shearEnergy[e] = t.eShearAll[e] / a;
        }

        // the surface where it is now, and its fields
        const std::string file = wall.name() + stepName;
        Hdf5Output h5(dir_ / file);
        h5.write("points", wall.placedVertices());
        h5.write("triangles", mesh.vertexIndices().data(), nt, 3);
        h5.write("normalStress", out.normalStress.data(), nt);
        h5.write("shearStress", out.shearStress.data(), nt);
        h5.write("traction", out.traction.data(), nt, 3);
        h5.write("impactPower", out.impactPower.data(), nt);
        h5.write("shearPower", out.shearPower.data(), nt);
        h5.write("impactEnergy", out.impactEnergy.data(), nt);
        h5.write("shearEnergy", out.shearEnergy.data(), nt);
        h5.write("contacts", out.contacts.data(), nt);
        h5.write("area", out.area.data(), nt);
        h5.attribute("time", sim.time());
        h5.attribute("averagedOver", span);
        h5.commit();
        t.records.push_back({file, sim.time()});
        writeIndex(t, wall.name());

        for (auto* v : {&t.fn, &t.ft, &t.eImpact, &t.eShear, &t.contacts})
            std::fill(v->begin(), v->end(), 0.0);
        std::fill(t.f.begin(), t.f.end(), 0.0);
    }
    timeAtRecord_ = sim.time();
}

void WallStressesFunction::writeIndex(const Tally& t, const std::string& wallName) const {
    const std::string nt = std::to_string(t.fn.size());
    std::vector<XdmfGrid> grids;
    for (const Record& r : t.records) {
        std::string g = xdmfTriangleSurface(r.file, t.fn.size(), t.nVertices);
        for (const char* f : {"normalStress", "shearStress", "traction", "impactPower",
                              "shearPower", "impactEnergy", "shearEnergy", "contacts", "area"})
            g += xdmfAttribute(r.file, f, {f, nt, std::string(f) == "traction" ? 3 : 1}, "Cell");
        grids.push_back({r.file, r.time, g});
    }
    writeXdmfIndex(dir_ / (wallName + ".xdmf"), wallName, grids);
}

std::unique_ptr<FunctionObject> makeWallStressesFunction(const std::string& name, const Dict& d) {
    return std::make_unique<WallStressesFunction>(name, d);
}

} // namespace dem
