#include "case/Case.hpp"

#include "laws/ContactLawTable.hpp"
#include "core/Error.hpp"
#include "creation/Inlet.hpp"
#include "creation/Outlet.hpp"
#include "creation/ParticleCreation.hpp"
#include "geometry/ChuteGeometry.hpp"
#include "geometry/HopperGeometry.hpp"
#include "geometry/MillGeometry.hpp"
#include "geometry/ScreenDeckGeometry.hpp"
#include "io/Dict.hpp"
#include "io/NumberRows.hpp"
#include "walls/MeshWall.hpp"
#include "mesh/StlFile.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <iostream>
#include <memory>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

void readMaterials(const Dict& root, Simulation& sim) {
    const Dict mats = root.sub("materials");
    if (mats.keys().empty()) mats.failHere("define at least one material");
    for (const std::string& name : mats.keys()) {
        const Dict m = mats.sub(name);
        Material mat;
        mat.name = name;
        mat.density = m.getNonNegative("density", 0.0);
        mat.youngsModulus = m.getNonNegative("youngsModulus", 0.0);
        mat.poissonRatio = m.getInRange("poissonRatio", -0.999, 0.4999, 0.25);
        m.rejectUnknown();
        sim.materials.push_back(mat);
    }
}

int materialRef(const Dict& d, const std::string& key, const Simulation& sim) {
    const std::string name = d.getString(key);
    const int k = sim.materialIndex(name);
    if (k < 0) {
        std::string list;
        for (const auto& m : sim.materials)
            list += (list.empty() ? "" : ", ") + m.name;
        d.fail(key, "the name of a material defined under 'materials' (" + list + ")");
    }
    return k;
}

/// The file named under `key`, relative to the case directory unless absolute.
fs::path casePath(const Dict& d, const std::string& key, const fs::path& caseDir) {
    const fs::path f = d.getString(key);
    return f.is_relative() ? caseDir / f : f;
}

/// A direction under `key` (any length but zero; the caller normalises it where it must).
Vec3 getDirection(const Dict& d, const std::string& key) {
    const Vec3 v = d.getVec3(key);
    if (!(v.norm() > 0)) d.fail(key, "a non-zero direction");
    return v;
}
Vec3 getDirection(const Dict& d, const std::string& key, const Vec3& fallback) {
    return d.has(key) ? getDirection(d, key) : fallback;
}

/// A number, or three numbers (one per axis).
Vec3 getScalarOrVec3(const Dict& d, const std::string& key, const Vec3& fallback) {
    if (!d.has(key)) return fallback;
    if (d.isList(key)) return d.getVec3(key);
    const double v = d.getDouble(key);
    return Vec3(v, v, v);
}

/// A prescribed motion table: rows "t dx dy dz [angle in degrees]", '#' comments, times
/// increasing, at least two rows, all rows alike.
std::shared_ptr<const MotionTable> readMotionTable(const fs::path& file) {
    auto t = std::make_shared<MotionTable>();
    std::size_t columns = 0;
    for (const NumberRow& row :
         readNumberRows(file, "motion table", "numbers: t dx dy dz [angle in degrees]")) {
        const std::vector<double>& v = row.values;
        const std::string where = rowWhere(file, row);
        if (v.size() != 4 && v.size() != 5)
            throw CaseError(where + "expected 4 or 5 columns (t dx dy dz [angle]), got " +
                            std::to_string(v.size()));
        if (columns && v.size() != columns)
            throw CaseError(where + "every row needs the same columns as the first");
        columns = v.size();
        if (!t->time.empty() && !(v[0] > t->time.back()))
            throw CaseError(where + "times must increase");
        t->time.push_back(v[0]);
        t->d.emplace_back(v[1], v[2], v[3]);
        if (columns == 5) t->angle.push_back(v[4] * kPi / 180.0);
    }
    if (t->time.size() < 2) throw CaseError(file.string() + ": a motion table needs two rows");
    return t;
}

/// The wall's motion. defRadius > 0: a drum (cylinder or mill) of that radius, which turns
/// about its own axis (defOrigin, defAxis) and has a critical speed; ownAxisOnly: a cylinder wall,
/// which may only turn about its own axis (its shape stays put that way).
Motion readMotion(const Dict& w, const Vec3& defOrigin, const Vec3& defAxis, double defRadius,
                  const Simulation& sim, double meanRadius, bool ownAxisOnly = false,
                  const fs::path& caseDir = {}) {
    Motion m;
    if (!w.has("motion")) return m;
    const Dict d = w.sub("motion");
    const std::string type =
        ownAxisOnly
            ? d.getChoice("type", {"static", "rotation"})
            : d.getChoice("type", {"static", "rotation", "vibration", "translation", "table"});
    m.origin = defOrigin;
    if (type == "rotation") {
        m.kind = Motion::Kind::Rotation;
        if (ownAxisOnly && (d.has("origin") || d.has("axis")))
            d.fail(d.has("origin") ? "origin" : "axis",
                   "no 'origin' or 'axis' for a cylinder wall: it rotates about its own axis");
        m.origin = d.getVec3("origin", defOrigin);
        m.axis = getDirection(d, "axis", defAxis).normalized();
        d.requireOneOf({"rpm", "criticalSpeedFraction"},
                       "give exactly one of 'rpm' or 'criticalSpeedFraction'");
        if (d.has("rpm")) {
            m.omega = d.getDouble("rpm") * 2.0 * kPi / 60.0;
        } else {
            if (!(defRadius > 0))
                d.fail("criticalSpeedFraction",
                       "a cylinder or mill wall (only a drum has a critical speed)");
            // centrifuging speed of a particle of mean size touching the shell
            const double g = sim.gravity.norm();
            const double wc = std::sqrt(g / (defRadius - meanRadius));
            m.omega = d.getPositive("criticalSpeedFraction") * wc;
        }
    } else if (type == "vibration") {
        m.kind = Motion::Kind::Vibration;
        m.frequency = d.getPositive("frequency");
        // amplitude: three numbers (per axis), or one along 'direction'
        if (d.has("direction")) {
            const Vec3 dir = getDirection(d, "direction");
            if (d.isList("amplitude"))
                d.fail("amplitude", "one number (the amplitude along 'direction')");
            m.amplitude = d.getPositive("amplitude") * dir.normalized();
        } else {
            if (!d.isList("amplitude"))
                d.fail("amplitude", "[ax, ay, az] in m (or one number with a 'direction')");
            m.amplitude = d.getVec3("amplitude");
        }
        m.phase = getScalarOrVec3(d, "phase", Vec3::Zero()) * (kPi / 180.0);
        // a vibrating wall turns about nothing; torques are taken about its moving origin
        m.origin = d.getVec3("origin", defOrigin);
    } else if (type == "translation") {
        m.kind = Motion::Kind::Translation;
        m.velocity = d.getVec3("velocity");
    } else if (type == "table") {
        m.kind = Motion::Kind::Table;
        const fs::path f = casePath(d, "file", caseDir);
        try {
            m.table = readMotionTable(f);
        } catch (const CaseError& e) {
            d.fail("file", std::string("a motion table: ") + e.what());
        }
        m.origin = d.getVec3("origin", defOrigin);
        m.axis = getDirection(d, "axis", defAxis).normalized();
    }
    if (type == "vibration" || type == "translation") m.start = d.getNonNegative("start", 0.0);
    d.rejectUnknown();
    return m;
}

/// Scale (number or per axis), then rotation {axis, angle in degrees} about the origin, then
/// translation, as given under 'transform' (for meshes read from files).
void applyTransform(const Dict& w, std::vector<Triangle>& tris) {
    if (!w.has("transform")) return;
    const Dict t = w.sub("transform");
    const Vec3 scale = getScalarOrVec3(t, "scale", Vec3::Ones());
    if (!(scale.minCoeff() > 0)) t.fail("scale", "positive factors");
    Mat3 R = Mat3::Identity();
    if (t.has("rotate")) {
        const Dict r = t.sub("rotate");
        const Vec3 axis = getDirection(r, "axis");
        R = Eigen::AngleAxisd(r.getDouble("angle") * kPi / 180.0, axis.normalized())
                .toRotationMatrix();
        r.rejectUnknown();
    }
    const Vec3 shift = t.getVec3("translate", Vec3::Zero());
    t.rejectUnknown();
    for (Triangle& tri : tris)
        for (Vec3& v : tri)
            v = R * v.cwiseProduct(scale) + shift;
}

MillSpec readMill(const Dict& w) {
    MillSpec m;
    m.diameter = w.getPositive("diameter");
    m.length = w.getPositive("length");
    m.centre = w.getVec3("centre", Vec3::Zero());
    m.axis = getDirection(w, "axis", Vec3::UnitX()).normalized();
    m.endWalls = w.getBool("endWalls", true);
    m.segments = static_cast<int>(w.getInt("segments", 96));
    if (m.segments < 12) w.fail("segments", "at least 12 facets around the shell");
    if (w.has("lifters")) {
        const Dict l = w.sub("lifters");
        m.lifters.count = static_cast<int>(l.getInt("count"));
        if (m.lifters.count < 0) l.fail("count", "a number of lifters >= 0");
        m.lifters.height = l.getPositive("height");
        if (!(m.lifters.height < 0.5 * m.diameter))
            l.fail("height", "a height below the mill's radius");
        m.lifters.topWidth = l.getNonNegative("topWidth", 0.0);
        m.lifters.faceAngle = l.getInRange("faceAngle", -79.0, 79.0, 0.0);
        l.rejectUnknown();
        if (!liftersFit(m))
            l.fail("count", "lifters that fit around the shell (their bases overlap)");
    }
    return m;
}

/// A mesh wall from triangles: checks the mesh (warnings name triangles), writes it as STL if
/// asked ('writeStl', relative to the case), and places it under its motion.
void addMeshWall(const Dict& w, Simulation& sim, const fs::path& caseDir, const std::string& name,
                 int mat, std::vector<Triangle> tris, const Motion& motion,
                 bool openByDesign = false) {
    TriangleMesh mesh(tris);
    MeshReport report = mesh.check();
    if (openByDesign) report.openEdges.clear(); // a hopper's outlet and top are meant to be open
    for (const std::string& line : report.warnings("wall '" + name + "'"))
        std::cerr << "Warning: " << line << "\n";
    if (w.has("writeStl")) {
        const fs::path f = casePath(w, "writeStl", caseDir);
        if (!f.parent_path().empty()) fs::create_directories(f.parent_path());
        writeStl(f, tris, false, name);
    }
    sim.walls.push_back(std::make_unique<MeshWall>(name, mat, motion, std::move(mesh)));
}

void readWalls(const Dict& root, Simulation& sim, double meanRadius, const fs::path& caseDir) {
    if (!root.has("walls")) return;
    std::set<std::string> names;
    for (const Dict& w : root.list("walls")) {
        const std::string name = w.getString("name");
        if (!names.insert(name).second) w.fail("name", "a name not used by another wall");
        const std::string type = w.getChoice("type", {"plane", "box", "cylinder", "mesh", "mill",
                                                      "hopper", "screenDeck", "chute", "terrain"});
        const int mat = materialRef(w, "material", sim);
        if (type == "plane") {
            const Vec3 pt = w.getVec3("point");
            const Vec3 n = getDirection(w, "normal");
            const Motion m = readMotion(w, pt, Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            sim.walls.push_back(std::make_unique<PlaneWall>(name, mat, m, pt, n));
        } else if (type == "box") {
            const Vec3 lo = w.getVec3("min"), hi = w.getVec3("max");
            if (!((hi - lo).minCoeff() > 0)) w.fail("max", "max > min in every direction");
            sim.walls.push_back(std::make_unique<BoxWall>(name, mat, lo, hi));
        } else if (type == "cylinder") {
            const Vec3 base = w.getVec3("base");
            const Vec3 axis = getDirection(w, "axis");
            const double radius = w.getPositive("radius");
            const double length = w.getPositive("length");
            const bool capped = w.getBool("capped", true);
            const Motion m = readMotion(w, base, axis.normalized(), radius, sim, meanRadius, true);
            sim.walls.push_back(
                std::make_unique<CylinderWall>(name, mat, m, base, axis, radius, length, capped));
        } else if (type == "mesh") {
            const fs::path f = casePath(w, "file", caseDir);
            std::vector<Triangle> tris;
            try {
                tris = readStl(f);
            } catch (const CaseError& e) {
                w.fail("file", std::string("an STL file (ASCII or binary): ") + e.what());
            }
            applyTransform(w, tris);
            const Motion m =
                readMotion(w, Vec3::Zero(), Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, std::move(tris), m);
        } else if (type == "chute") {
            ChuteSpec ch;
            ch.origin = w.getVec3("origin", Vec3::Zero());
            ch.length = w.getPositive("length");
            ch.width = w.getPositive("width");
            ch.angle = w.getInRange("angle", -88.0, 88.0);
            ch.sideHeight = w.getNonNegative("sideHeight", 0.0);
            ch.cell = w.getNonNegative("cell", 0.0);
            const Motion m =
                readMotion(w, ch.origin, Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, chuteTriangles(ch), m, true);
        } else if (type == "terrain") {
            const fs::path f = casePath(w, "file", caseDir);
            std::vector<std::vector<double>> z;
            try {
                z = readHeightGrid(f);
            } catch (const CaseError& e) {
                w.fail("file", std::string("a grid of heights: ") + e.what());
            }
            const Vec3 o = w.getVec3("origin", Vec3::Zero());
            // spacing: one number, or [dx, dy]
            double dx = 0, dy = 0;
            if (w.isList("spacing")) {
                const std::vector<double> sp = w.getDoubleList("spacing");
                if (sp.size() == 2) dx = sp[0], dy = sp[1];
            } else {
                dx = dy = w.getDouble("spacing");
            }
            if (!(dx > 0 && dy > 0)) w.fail("spacing", "a positive grid spacing (dx, or [dx, dy])");
            for (auto& row : z)
                for (double& h : row)
                    h += o.z();
            const Motion m = readMotion(w, o, Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, terrainTriangles(z, o.x(), o.y(), dx, dy), m,
                        true);
        } else if (type == "screenDeck") {
            ScreenDeckSpec s;
            s.origin = w.getVec3("origin", Vec3::Zero());
            s.width = w.getPositive("width");
            s.panels.clear();
            for (const Dict& pd : w.list("panels")) {
                ScreenPanel panel;
                panel.length = pd.getPositive("length");
                panel.angle = pd.getInRange("angle", -79.0, 79.0);
                pd.rejectUnknown();
                s.panels.push_back(panel);
            }
            if (s.panels.empty()) w.fail("panels", "at least one panel {length, angle}");
            const Dict ap = w.sub("aperture");
            s.slotted = ap.getChoice("shape", {"square", "slot"}) == "slot";
            s.aperture = ap.getPositive("size");
            if (s.slotted) s.slotLength = ap.getPositive("slotLength");
            s.openArea = ap.getInRange("openArea", 0.01, 0.9);
            ap.rejectUnknown();
            s.thickness = w.getNonNegative("thickness", 0.0);
            const Motion m =
                readMotion(w, s.origin, Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, screenDeckTriangles(s), m, true);
        } else if (type == "hopper") {
            HopperSpec h;
            const std::string shape = w.getChoice("shape", {"conical", "wedge"});
            h.kind = shape == "conical" ? HopperSpec::Kind::Conical : HopperSpec::Kind::Wedge;
            h.outlet = w.getVec3("outlet", Vec3::Zero());
            if (h.kind == HopperSpec::Kind::Conical) {
                h.outletSize = w.getPositive("outletDiameter");
            } else {
                h.outletSize = w.getPositive("outletWidth");
                h.length = w.getPositive("length");
            }
            h.halfAngle = w.getInRange("halfAngle", 1.0, 85.0);
            h.height = w.getPositive("height");
            h.binHeight = w.getNonNegative("binHeight", 0.0);
            h.segments = static_cast<int>(w.getInt("segments", 64));
            if (h.segments < 12) w.fail("segments", "at least 12 facets around the hopper");
            const Motion m =
                readMotion(w, h.outlet, Vec3::UnitZ(), 0.0, sim, meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, hopperTriangles(h), m, true);
        } else { // mill
            const MillSpec spec = readMill(w);
            const Motion m = readMotion(w, spec.centre, spec.axis, 0.5 * spec.diameter, sim,
                                        meanRadius, false, caseDir);
            addMeshWall(w, sim, caseDir, name, mat, millTriangles(spec), m);
        }
        w.rejectUnknown();
    }
}

void readInletsAndOutlets(const Dict& root, Simulation& sim) {
    std::set<std::string> names;
    if (root.has("inlets"))
        for (const Dict& d : root.list("inlets")) {
            const std::string name = d.getString("name");
            if (!names.insert(name).second)
                d.fail("name", "a name not used by another inlet or outlet");
            InletSpec s;
            s.material = materialRef(d, "material", sim);
            s.density = sim.materials[s.material].density;
            if (!(s.density > 0))
                d.fail("material", "a material with a positive 'density' (particles need mass)");
            s.region = Region::read(d.sub("region"));
            s.sizes = SizeDistribution::read(d.sub("diameter"));
            if (d.has("shape")) s.shapes = ShapeDistribution::read(d.sub("shape"));
            d.requireOneOf({"massRate", "numberRate"},
                           "give exactly one of 'massRate' (kg/s) or 'numberRate' (1/s)");
            if (d.has("massRate")) s.massRate = d.getPositive("massRate");
            if (d.has("numberRate")) s.numberRate = d.getPositive("numberRate");
            s.velocity = d.getVec3("velocity", Vec3::Zero());
            s.start = d.getNonNegative("start", 0.0);
            if (d.has("end")) {
                s.end = d.getDouble("end");
                if (!(s.end > s.start)) d.fail("end", "a time after 'start'");
            }
            const double dMin = s.sizes.minDiameter();
            if (!s.region.fits(0.5 * (s.region.lo() + s.region.hi()), 0.5 * s.sizes.maxDiameter()))
                d.fail("region", "a region that holds the largest particle (" +
                                     fmt(s.sizes.maxDiameter()) + " m)");
            d.rejectUnknown();
            // the time step and skin must allow for the particles to come: the lightest the
            // inlet makes (a superquadric's off-centre blows meet less inertia: half, as a bound
            // for aspect ratios to 3)
            const double m = s.density * kPi / 6.0 * dMin * dMin * dMin;
            sim.expectParticle(s.material, s.shapes.spheres() ? m : 0.5 * m, 0.5 * dMin);
            sim.exchanges.push_back(std::make_unique<Inlet>(name, s));
        }
    if (root.has("outlets"))
        for (const Dict& d : root.list("outlets")) {
            const std::string name = d.getString("name");
            if (!names.insert(name).second)
                d.fail("name", "a name not used by another inlet or outlet");
            OutletSpec s;
            d.requireOneOf({"region", "plane"}, "give exactly one of 'region' or 'plane'");
            if (d.has("region")) {
                s.region = Region::read(d.sub("region"));
            } else {
                const Dict pl = d.sub("plane");
                s.planePoint = pl.getVec3("point");
                s.planeNormal = pl.getVec3("normal");
                if (!(s.planeNormal.norm() > 0))
                    pl.fail("normal", "a non-zero direction (particles beyond it are removed)");
                pl.rejectUnknown();
            }
            d.rejectUnknown();
            sim.exchanges.push_back(std::make_unique<Outlet>(name, s));
        }
}

void readParticles(const Dict& root, Simulation& sim, const fs::path& caseDir) {
    if (!root.has("particles")) return;
    for (const Dict& b : root.list("particles")) {
        const int mat = materialRef(b, "material", sim);
        const double rho = sim.materials[mat].density;
        if (!(rho > 0))
            b.fail("material", "a material with a positive 'density' (particles need mass)");
        b.requireOneOf({"fill", "file"}, "give exactly one of 'fill' or 'file'");
        if (b.has("file")) {
            const fs::path f = casePath(b, "file", caseDir);
            if (!fs::is_regular_file(f))
                b.fail("file", "a particle file (" + f.string() + " does not exist)");
            readParticleFile(sim.particles, f.string(), mat, rho);
        } else {
            const Dict f = b.sub("fill");
            FillRequest req;
            req.material = mat;
            req.density = rho;
            req.region = Region::read(f.sub("region"));
            req.sizes = SizeDistribution::read(f.sub("diameter"));
            if (f.has("shape")) req.shapes = ShapeDistribution::read(f.sub("shape"));
            f.requireOneOf({"packing", "count"},
                           "give exactly one of 'packing' (solid fraction) or 'count'");
            if (f.has("packing")) req.packing = f.getInRange("packing", 1e-9, 0.74);
            if (f.has("count")) {
                const long n = f.getInt("count");
                if (n <= 0) f.fail("count", "a positive number of particles");
                req.count = static_cast<std::size_t>(n);
            }
            req.velocity = f.getVec3("velocity", Vec3::Zero());
            req.lattice = f.getChoice("arrangement", {"random", "lattice"}, "random") == "lattice";
            std::mt19937_64 rng(static_cast<std::uint64_t>(f.getInt("seed", 1)));
            f.rejectUnknown();
            fillRegion(sim.particles, req, rng, f.where() + ": '" + f.path() + "'");
        }
        b.rejectUnknown();
    }
}

void readInteractions(const Dict& root, Simulation& sim) {
    const int nm = static_cast<int>(sim.materials.size());
    sim.lawIndex.assign(nm * nm, -1);
    // heaviest and largest particle per material, for the laws' stiffness-from-overlap helper
    std::vector<double> maxMass(nm, 0.0), maxDiam(nm, 0.0);
    for (std::size_t i = 0; i < sim.particles.size(); ++i) {
        const int t = sim.particles.type[i];
        maxMass[t] = std::max(maxMass[t], sim.particles.mass[i]);
        maxDiam[t] = std::max(maxDiam[t], 2 * sim.particles.radius[i]);
    }
    for (const Dict& d : root.list("interactions")) {
        const std::vector<std::string> between = d.getStringList("between");
        if (between.size() != 2) d.fail("between", "a list of two material names");
        int ab[2];
        for (int k = 0; k < 2; ++k) {
            ab[k] = sim.materialIndex(between[k]);
            if (ab[k] < 0) {
                std::string list;
                for (const auto& m : sim.materials)
                    list += (list.empty() ? "" : ", ") + m.name;
                d.fail("between", "names of materials defined under 'materials' (" + list + "; '" +
                                      between[k] + "' is not one)");
            }
        }
        if (sim.lawIndex[ab[0] * nm + ab[1]] >= 0)
            d.fail("between", "a material pair not already given an interaction");
        // a wall (no particles of its material) is infinitely heavy: m* = m of the particle
        const double ma = maxMass[ab[0]], mb = maxMass[ab[1]];
        const double mEff = (ma > 0 && mb > 0) ? ma * mb / (ma + mb) : std::max(ma, mb);
        const ContactLawInput in{d, sim.materials[ab[0]], sim.materials[ab[1]], mEff,
                                 std::max(maxDiam[ab[0]], maxDiam[ab[1]])};
        try {
            sim.setLaw(ab[0], ab[1], makeContactLaw(in));
        } catch (const std::invalid_argument& e) {
            d.failHere(e.what());
        }
        d.rejectUnknown();
    }
}

/// Every pair that can meet (particle-particle, particle-wall) must have a law.
void checkInteractionsComplete(const Dict& root, const Simulation& sim) {
    std::set<int> partMats, wallMats;
    for (int t : sim.particles.type)
        partMats.insert(t);
    for (const auto& e : sim.expectedParticles())
        partMats.insert(e.type);
    for (const auto& w : sim.walls)
        wallMats.insert(w->material());
    std::string missing;
    auto need = [&](int a, int b) {
        if (!sim.law(a, b)) {
            const std::string pr = sim.materials[a].name + "-" + sim.materials[b].name;
            if (missing.find(pr) == std::string::npos)
                missing += (missing.empty() ? "" : ", ") + pr;
        }
    };
    for (int a : partMats) {
        for (int b : partMats)
            need(std::min(a, b), std::max(a, b));
        for (int w : wallMats)
            need(a, w);
    }
    if (!missing.empty())
        throw CaseError(root.where("interactions") + ": 'interactions': no interaction given for " +
                        missing + " (add an entry with 'between: [a, b]')");
}

void readTimeAndOutput(const Dict& root, Case& c) {
    Simulation& sim = c.sim;
    RunControl& rc = c.control;
    const Dict t = root.sub("time");
    rc.endTime = t.getPositive("endTime");
    rc.stepsPerCollision = t.getDouble("stepsPerCollision", 20.0);
    if (!(rc.stepsPerCollision >= 5.0))
        t.fail("stepsPerCollision", "at least 5 steps per collision (fewer is unstable or wrong)");
    rc.impactVelocity = t.getPositive("impactVelocity", 1.0);
    rc.collisionTime = sim.minCollisionTime(rc.impactVelocity);
    if (t.has("timeStep")) {
        sim.dt = t.getPositive("timeStep");
        rc.userTimeStep = true;
        if (std::isfinite(rc.collisionTime) && sim.dt > rc.collisionTime / 5.0)
            t.fail("timeStep", "at most t_c/5 = " + fmt(rc.collisionTime / 5.0) +
                                   " s (binary collision time t_c = " + fmt(rc.collisionTime) +
                                   " s); a larger step is unstable or inaccurate");
    } else {
        if (!std::isfinite(rc.collisionTime))
            t.fail("timeStep", "a time step (there are no contacts to derive one from)");
        sim.dt = rc.collisionTime / rc.stepsPerCollision;
    }
    t.rejectUnknown();

    const Dict out = root.subOrEmpty("output");
    const Dict outP = out.subOrEmpty("particles"), outR = out.subOrEmpty("restart"),
               outL = out.subOrEmpty("log");
    rc.particlesInterval = outP.getNonNegative("interval", rc.endTime / 20);
    rc.restartInterval = outR.getNonNegative("interval", 0.0);
    rc.logInterval = outL.getNonNegative("interval", rc.endTime / 20);
    outP.rejectUnknown();
    outR.rejectUnknown();
    outL.rejectUnknown();
    out.rejectUnknown();

    const Dict fns = root.subOrEmpty("functions");
    for (const std::string& name : fns.keys()) {
        const Dict f = fns.sub(name);
        rc.functions.push_back(makeFunctionObject(name, f));
        f.rejectUnknown();
    }
    // booking dissipation costs a second pass over the contacts: only when an energy budget is
    // asked for
    sim.trackEnergy = false;
    for (const auto& fo : rc.functions)
        if (dynamic_cast<const EnergyFunction*>(fo.get())) sim.trackEnergy = true;
    sim.recordWallSamples = false;
    for (const auto& fo : rc.functions)
        if (fo->needsWallSamples()) sim.recordWallSamples = true;
}

} // namespace

std::unique_ptr<Case> loadCase(const fs::path& caseDir) {
    auto c = std::make_unique<Case>();
    c->dir = caseDir;
    c->file = caseDir / "dem.yaml";
    if (!fs::exists(c->file))
        throw CaseError(c->file.string() +
                        ": no case file (expected dem.yaml in the case directory)");
    const Dict root = Dict::load(c->file.string());
    // a misspelt section would otherwise show up as a missing one, or not at all
    root.rejectUnknown({"time", "gravity", "materials", "interactions", "particles", "walls",
                        "neighbour", "integration", "output", "functions", "inlets", "outlets"});
    Simulation& sim = c->sim;
    // sections are read in dependency order; 'time' needs particles and laws for t_c
    sim.gravity = root.getVec3("gravity", Vec3(0, 0, -9.81));
    readMaterials(root, sim);
    readParticles(root, sim, caseDir);
    readInletsAndOutlets(root, sim);
    double meanR = 0;
    for (double r : sim.particles.radius)
        meanR += r;
    if (!sim.particles.radius.empty()) meanR /= static_cast<double>(sim.particles.radius.size());
    readWalls(root, sim, meanR, caseDir);
    readInteractions(root, sim);
    checkInteractionsComplete(root, sim);

    const Dict nb = root.subOrEmpty("neighbour");
    double dMin = std::numeric_limits<double>::infinity();
    for (double r : sim.particles.radius)
        dMin = std::min(dMin, 2 * r);
    for (const auto& e : sim.expectedParticles())
        dMin = std::min(dMin, 2 * e.radius);
    if (!std::isfinite(dMin)) dMin = 0.0;
    sim.skin = nb.getNonNegative("skin", 0.25 * dMin);
    nb.rejectUnknown();
    const Dict integ = root.subOrEmpty("integration");
    sim.sphereOrientation = integ.getBool("sphereOrientation", true);
    integ.rejectUnknown();

    readTimeAndOutput(root, *c);
    root.rejectUnknown();
    return c;
}

} // namespace dem
