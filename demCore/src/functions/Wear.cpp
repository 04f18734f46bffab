#include "functions/Wear.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Dict.hpp"
#include "io/Hdf5File.hpp"
#include "io/XdmfIndex.hpp"
#include "mesh/StlFile.hpp"
#include "sim/Simulation.hpp"
#include "walls/MeshWall.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

WearFunction::WearFunction(const std::string& name, const Dict& d) : FunctionObject(name, d) {
    if (!(interval_ > 0.0)) d.fail("interval", "the time between records, > 0 s");
    if (d.has("walls")) wallNames_ = d.getStringList("walls");
    if (!d.has("archard") && !d.has("finnie") && !d.has("oka"))
        d.failHere("expected at least one wear law: archard, finnie or oka");
    if (d.has("archard")) {
        const Dict a = d.sub("archard");
        archard_ = a.getPositive("coefficient");
        a.rejectUnknown({"coefficient"});
    }
    if (d.has("finnie") && d.has("oka")) d.failHere("one impact wear law, finnie or oka, not both");
    if (d.has("finnie")) {
        const Dict f = d.sub("finnie");
        impact_ = Impact::finnie;
        finnie_ = f.getPositive("coefficient");
        f.rejectUnknown({"coefficient"});
    }
    if (d.has("oka")) {
        const Dict o = d.sub("oka");
        impact_ = Impact::oka;
        oka_.e90 = o.getPositive("e90");
        oka_.vRef = o.getPositive("vRef", oka_.vRef);
        oka_.dRef = o.getPositive("dRef", oka_.dRef);
        oka_.k2 = o.getNonNegative("k2", oka_.k2);
        oka_.k3 = o.getNonNegative("k3", oka_.k3);
        oka_.n1 = o.getNonNegative("n1", oka_.n1);
        oka_.n2 = o.getNonNegative("n2", oka_.n2);
        oka_.hardness = o.getPositive("hardness");
        oka_.wallDensity = o.getPositive("wallDensity");
        o.rejectUnknown({"e90", "vRef", "dRef", "k2", "k3", "n1", "n2", "hardness", "wallDensity"});
    }
    if (d.has("evolve")) {
        const Dict e = d.sub("evolve");
        evolve_ = true;
        moveInterval_ = e.getPositive("interval");
        acceleration_ = e.getPositive("acceleration", 1.0);
        e.rejectUnknown({"interval", "acceleration"});
    }
    timeStart_ = d.getNonNegative("timeStart", 0.0);
    writeStl_ = d.getBool("writeStl", false);
    if (d.has("profile")) profile_ = SamplingPlane::read(d.sub("profile"));
    d.rejectUnknown(
        {"type", "interval", "walls", "archard", "finnie", "oka", "evolve", "writeStl", "profile"});
}

void WearFunction::start(const Simulation& sim, const fs::path& caseDir) {
    books_.clear();
    recordBytes_ = 0.0;
    booksIndex_.assign(sim.walls.size(), -1);
    const std::vector<std::size_t> chosen = meshWallsNamed(sim, wallNames_, "wear");
    std::vector<std::string> columns = {"time"};
    for (std::size_t w : chosen) {
        Books b;
        b.wall = w;
        b.mesh = static_cast<const MeshWall*>(sim.walls[w].get());
        const TriangleMesh& m = b.mesh->mesh();
        for (auto* v : {&b.abrasion, &b.impact, &b.pendingVolume, &b.side, &b.moved})
            v->assign(m.nTriangles(), 0.0);
        // points (3 doubles), triangles (3 int64), 5 fields of a double a triangle
        recordBytes_ +=
            24.0 * static_cast<double>(m.nVertices()) + 64.0 * static_cast<double>(m.nTriangles());
        for (std::size_t v = 0; v < m.nVertices(); ++v)
            b.original.push_back(m.vertex(v));
        b.vertices = b.original;
        booksIndex_[w] = static_cast<int>(books_.size());
        books_.push_back(std::move(b));
        const std::string& wn = sim.walls[w]->name();
        for (const char* c : {"_abrasion", "_impact", "_maxDepth", "_maxMoved"})
            columns.push_back(wn + c);
    }
    records_.assign(books_.size(), {});
    dir_ = outputDir(caseDir, sim.time());
    series_ = openDat(caseDir, sim.time(), "wear.dat", columns);
    lastMove_ = sim.time();
}

WearFunction::Books* WearFunction::booksOf(int wall) {
    if (wall < 0 || static_cast<std::size_t>(wall) >= booksIndex_.size()) return nullptr;
    const int k = booksIndex_[static_cast<std::size_t>(wall)];
    return k < 0 ? nullptr : &books_[static_cast<std::size_t>(k)];
}

void WearFunction::contacts(const Simulation& sim, const std::vector<ContactEvent>& events) {
    if (sim.time() < timeStart_ - 0.5 * sim.dt) return;
    for (const ContactEvent& e : events) {
        Books* b = booksOf(e.wall);
        if (!b || e.facet < 0) continue;
        const auto t = static_cast<std::size_t>(e.facet);
        // which side of the triangle the particles are on (its normal turned to where it is)
        const Vec3 n = b->mesh->placed(b->mesh->mesh().normal(t)) - b->mesh->placed(Vec3::Zero());
        b->side[t] += e.normal.dot(n);
        if (archard_ > 0.0) {
            const double dv =
                archard_ * std::max(0.0, e.normalForce()) * e.tangentialVelocity().norm() * sim.dt;
            b->abrasion[t] += dv;
            b->pendingVolume[t] += dv;
        }
    }
}

void WearFunction::collisionsEnded(const Simulation& sim, const std::vector<Collision>& ended) {
    for (const Collision& c : ended) {
        Books* b = booksOf(c.wall);
        if (!b || c.facet < 0 || c.start < timeStart_ - 0.5 * sim.dt) continue;
        const double v = std::hypot(c.impactSpeed, c.tangentialSpeed);
        if (!(v > 0.0)) continue;
        const double a = std::atan2(c.impactSpeed, c.tangentialSpeed); // from the surface
        const double dv = impact_ == Impact::finnie
                              ? finnie_ * c.massI * v * v * finnieAngleFunction(a)
                              : oka_.volume(c.massI, c.diameterI, v, a);
        const auto t = static_cast<std::size_t>(c.facet);
        b->impact[t] += dv;
        b->pendingVolume[t] += dv;
    }
}

void WearFunction::adjust(Simulation& sim) {
    if (!evolve_ || sim.time() < lastMove_ + moveInterval_ * (1.0 - 1e-9)) return;
    for (Books& b : books_)
        move(sim, b);
    lastMove_ = sim.time();
    sim.invalidateNeighbours();
}

void WearFunction::move(Simulation& sim, Books& b) {
    MeshWall& wall = static_cast<MeshWall&>(*sim.walls[b.wall]);
    const TriangleMesh& m = wall.mesh();
    // each vertex: the area-weighted mean of its triangles' worn depths along their normals,
    // sum_t A_t h_t s_t n_t / sum_t A_t with A_t h_t the volume, into the wall
    std::vector<Vec3> push(m.nVertices(), Vec3::Zero());
    std::vector<double> area(m.nVertices(), 0.0);
    for (std::size_t t = 0; t < m.nTriangles(); ++t) {
        if (m.degenerate(t)) continue;
        const double s = b.side[t] >= 0.0 ? 1.0 : -1.0;
        for (int k = 0; k < 3; ++k) {
            const auto v = static_cast<std::size_t>(m.triangle(t)[static_cast<std::size_t>(k)]);
            push[v] += b.pendingVolume[t] * s * m.normal(t);
            area[v] += m.area(t);
        }
    }
    for (std::size_t v = 0; v < m.nVertices(); ++v)
        if (area[v] > 0.0) b.vertices[v] -= acceleration_ * push[v] / area[v];
    wall.setVertices(b.vertices);
    std::fill(b.pendingVolume.begin(), b.pendingVolume.end(), 0.0);
    const TriangleMesh& now = wall.mesh();
    for (std::size_t t = 0; t < now.nTriangles(); ++t) {
        Vec3 shift = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            const auto v = static_cast<std::size_t>(now.triangle(t)[static_cast<std::size_t>(k)]);
            shift += (b.vertices[v] - b.original[v]) / 3.0;
        }
        b.moved[t] = shift.norm();
    }
}

void WearFunction::execute(const Simulation& sim) {
    series_ << sim.time();
    for (std::size_t k = 0; k < books_.size(); ++k) {
        Books& b = books_[k];
        const TriangleMesh& m = b.mesh->mesh();
        double abr = 0, imp = 0, deepest = 0, moved = 0;
        for (std::size_t t = 0; t < m.nTriangles(); ++t) {
            abr += b.abrasion[t], imp += b.impact[t];
            if (m.area(t) > 0.0)
                deepest = std::max(deepest, (b.abrasion[t] + b.impact[t]) / m.area(t));
            moved = std::max(moved, b.moved[t]);
        }
        series_ << " " << abr << " " << imp << " " << deepest << " " << moved;
        writeRecord(sim, b);
    }
    series_ << "\n";
    series_.flush();
    if (!series_) throw RunError("cannot write " + (dir_ / "wear.dat").string());
}

void WearFunction::writeRecord(const Simulation& sim, Books& b) {
    const std::size_t k = static_cast<std::size_t>(&b - books_.data());
    const std::string& wn = sim.walls[b.wall]->name();
    const TriangleMesh& m = b.mesh->mesh();
    const std::size_t nt = m.nTriangles(), nv = m.nVertices();
    std::vector<double> depth(nt), abr(nt), imp(nt), area(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        area[t] = m.area(t);
        const double inv = area[t] > 0.0 ? 1.0 / area[t] : 0.0;
        abr[t] = b.abrasion[t] * inv, imp[t] = b.impact[t] * inv;
        depth[t] = abr[t] + imp[t];
    }
    char stepName[32];
    std::snprintf(stepName, sizeof stepName, "_%06zu.h5", records_[k].size());
    const std::string file = wn + stepName;
    Hdf5Output h5(dir_ / file);
    h5.write("points", b.mesh->placedVertices());
    h5.write("triangles", m.vertexIndices().data(), nt, 3);
    h5.write("depth", depth.data(), nt);
    h5.write("abrasionDepth", abr.data(), nt);
    h5.write("impactDepth", imp.data(), nt);
    h5.write("moved", b.moved.data(), nt);
    h5.write("area", area.data(), nt);
    h5.attribute("time", sim.time());
    h5.attribute("acceleration", acceleration_);
    h5.commit();
    records_[k].push_back({file, sim.time()});

    const std::string snt = std::to_string(nt);
    std::vector<XdmfGrid> grids;
    for (const Record& r : records_[k]) {
        std::string g = xdmfTriangleSurface(r.file, nt, nv);
        for (const char* f : {"depth", "abrasionDepth", "impactDepth", "moved", "area"})
            g += xdmfAttribute(r.file, f, {f, snt, 1}, "Cell");
        grids.push_back({r.file, r.time, g});
    }
    writeXdmfIndex(dir_ / (wn + ".xdmf"), wn, grids);

    if (writeStl_) writeStl(dir_ / (wn + "_" + timeName(sim.time()) + ".stl"), m.soup());
    if (profile_) {
        // the section of the surface by the plane: a segment per triangle it cuts
        std::ostringstream s;
        s.precision(10);
        s << "# section of wall '" << wn << "' (in its frame at t = 0) by the plane through "
          << profile_->point.transpose() << " normal " << profile_->normal.transpose()
          << " at t = " << sim.time()
          << " s: one segment (two points x y z) per cut triangle, blank lines between\n";
        for (const Triangle& tri : m.soup()) { // the wall's own frame: a lifter stays put
            double sd[3];
            for (int c = 0; c < 3; ++c)
                sd[c] = profile_->side(tri[static_cast<std::size_t>(c)]);
            std::vector<Vec3> cut;
            for (int c = 0; c < 3; ++c) {
                const int e = (c + 1) % 3;
                if ((sd[c] < 0.0) != (sd[e] < 0.0)) {
                    const double f = sd[c] / (sd[c] - sd[e]);
                    cut.push_back(
                        tri[static_cast<std::size_t>(c)] +
                        f * (tri[static_cast<std::size_t>(e)] - tri[static_cast<std::size_t>(c)]));
                }
            }
            if (cut.size() != 2) continue;
            for (const Vec3& p : cut)
                s << p.x() << " " << p.y() << " " << p.z() << "\n";
            s << "\n";
        }
        writeFileAtomically(dir_ / (wn + "_profile_" + timeName(sim.time()) + ".dat"), s.str());
    }
}

void WearFunction::saveState(const fs::path& file) const {
    std::ostringstream s;
    s.precision(17);
    s << "wearState 1 " << books_.size() << " " << lastMove_ << "\n";
    for (const Books& b : books_) {
        s << b.wall << " " << b.vertices.size() << " " << b.abrasion.size() << "\n";
        for (std::size_t v = 0; v < b.vertices.size(); ++v)
            s << b.original[v].x() << " " << b.original[v].y() << " " << b.original[v].z() << " "
              << b.vertices[v].x() << " " << b.vertices[v].y() << " " << b.vertices[v].z() << "\n";
        for (std::size_t t = 0; t < b.abrasion.size(); ++t)
            s << b.abrasion[t] << " " << b.impact[t] << " " << b.pendingVolume[t] << " "
              << b.side[t] << " " << b.moved[t] << "\n";
    }
    writeFileAtomically(file, s.str());
}

void WearFunction::loadState(const fs::path& file, Simulation& sim) {
    std::ifstream in(file);
    std::string magic;
    int version = 0;
    std::size_t n = 0;
    in >> magic >> version >> n >> lastMove_;
    auto bad = [&](const std::string& what) {
        return RunError("function '" + name_ + "': " + file.string() + ": " + what +
                        " (the case's walls changed since the restart was written?)");
    };
    if (!in || magic != "wearState" || version != 1) throw bad("not a wear state file");
    if (n != books_.size())
        throw bad("it has " + std::to_string(n) + " walls, the case " +
                  std::to_string(books_.size()));
    for (Books& b : books_) {
        std::size_t wall = 0, nv = 0, nt = 0;
        in >> wall >> nv >> nt;
        if (!in || wall != b.wall || nv != b.vertices.size() || nt != b.abrasion.size())
            throw bad("wall " + std::to_string(b.wall) + " has another mesh");
        for (std::size_t v = 0; v < nv; ++v)
            in >> b.original[v].x() >> b.original[v].y() >> b.original[v].z() >>
                b.vertices[v].x() >> b.vertices[v].y() >> b.vertices[v].z();
        for (std::size_t t = 0; t < nt; ++t)
            in >> b.abrasion[t] >> b.impact[t] >> b.pendingVolume[t] >> b.side[t] >> b.moved[t];
        if (!in) throw bad("it ends early");
        static_cast<MeshWall&>(*sim.walls[b.wall]).setVertices(b.vertices);
    }
    sim.invalidateNeighbours();
}

std::unique_ptr<FunctionObject> makeWearFunction(const std::string& name, const Dict& d) {
    return std::make_unique<WearFunction>(name, d);
}

} // namespace dem
