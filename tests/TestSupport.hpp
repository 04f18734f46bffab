// Small helpers shared by the tests: build a Simulation by hand, without a case file; and
// DEM_REQUIRE, how a test reacts to a missing dependency.
#pragma once

#include "creation/ParticleCreation.hpp"
#include "functions/FunctionObject.hpp"
#include "geometry/MillGeometry.hpp"
#include "laws/HertzMindlin.hpp"
#include "laws/LinearSpringDashpot.hpp"
#include "motions/RotationMotion.hpp"
#include "sim/Simulation.hpp"
#include "walls/MeshWall.hpp"
#include "walls/PrimitiveWalls.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace demtest {

/// Whether tests may skip when something they need is missing: only when asked for with
/// DEM_ALLOW_MISSING=1 (./Alltest --allow-missing sets it). Otherwise, and so under CI, a
/// missing dependency fails the test, so that a suite cannot pass with its tests gone.
inline bool allowMissing() {
    const char* v = std::getenv("DEM_ALLOW_MISSING");
    return v != nullptr && std::string(v) == "1";
}

/// Requires `cond` (something the test needs: a tool, a built executable), else stops the test
/// with `reason` (a std::string or C string): a failure, or a skip under DEM_ALLOW_MISSING=1.
/// A plain statement in a test body or a fixture's SetUp (it returns from either).
#define DEM_REQUIRE(cond, reason)                                                                  \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            if (::demtest::allowMissing()) {                                                       \
                GTEST_SKIP() << (reason) << " [skipped: DEM_ALLOW_MISSING=1]";                     \
            } else {                                                                               \
                GTEST_FAIL() << "missing dependency: " << (reason)                                 \
                             << " [to skip instead: DEM_ALLOW_MISSING=1, ./Alltest "               \
                                "--allow-missing]";                                                \
            }                                                                                      \
        }                                                                                          \
    } while (false)

/// Starts function f in dir (registering it with the engine if it watches contacts), steps s
/// to tEnd with f after every step, and ends it.
inline void runWithFunction(dem::Simulation& s, dem::FunctionObject& f,
                            const std::filesystem::path& dir, double tEnd) {
    f.start(s, dir);
    if (dem::ContactObserver* o = f.contactObserver()) s.addObserver(o);
    while (s.time() < tEnd - 0.5 * s.dt) {
        s.step();
        f.maybeExecute(s);
    }
    s.closeCollisions();
    f.end(s);
}

/// The numeric rows of a whitespace-column file ('#' lines skipped).
inline std::vector<std::vector<double>> readRows(const std::filesystem::path& f) {
    std::vector<std::vector<double>> rows;
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::vector<double> r;
        double v;
        while (s >> v)
            r.push_back(v);
        if (!r.empty()) rows.push_back(r);
    }
    return rows;
}

/// A one-row file under a '# name name ...' header (a study's analysis.dat), as name -> value.
inline std::map<std::string, double> readNamedRow(const std::filesystem::path& f) {
    std::ifstream in(f);
    std::string header, values, name;
    std::getline(in, header);
    std::getline(in, values);
    std::istringstream names(header.substr(header.find('#') + 1)), row(values);
    std::map<std::string, double> out;
    double v = 0;
    while (names >> name && row >> v)
        out[name] = v;
    return out;
}

/// A simulation with one particle material (0) and one wall material (1), no gravity.
inline std::unique_ptr<dem::Simulation> makeSim(double density = 2500.0, double youngs = 0.0,
                                                double poisson = 0.25) {
    auto s = std::make_unique<dem::Simulation>();
    s->materials.push_back({"grain", density, youngs, poisson});
    s->materials.push_back({"wall", 0.0, youngs, poisson});
    s->lawIndex.assign(4, -1);
    s->gravity.setZero();
    return s;
}

inline void setLinearLaw(dem::Simulation& s, double kn, double e, double mu, double rolling = 0.0) {
    dem::LinearSpringDashpotParams p;
    p.kn = kn;
    p.common.restitution = e;
    p.common.friction = mu;
    p.common.rollingFriction = rolling;
    s.setLaw(0, 0, std::make_unique<dem::LinearSpringDashpot>(p));
    s.setLaw(0, 1, std::make_unique<dem::LinearSpringDashpot>(p));
}

/// A gas in the box [0, L]^3 with a box wall (material 1) around it: for each (diameter, count)
/// that many spheres of material 0 (density 2500) at random, non-overlapping places. Velocity
/// components are normal with deviation sigmaV; then, if spinScale > 0, spin components are
/// spinScale (rad/s per m/s) times draws of the same distribution. All from one generator
/// seeded with `seed`, in that order.
inline void fillBoxedGas(dem::Simulation& s, double L,
                         const std::vector<std::pair<double, std::size_t>>& sizes, unsigned seed,
                         double sigmaV, double spinScale = 0.0) {
    using dem::Vec3;
    s.walls.push_back(std::make_unique<dem::BoxWall>("box", 1, Vec3::Zero(), Vec3::Constant(L)));
    std::mt19937_64 rng(seed);
    for (const auto& [d, count] : sizes) {
        dem::FillRequest req;
        req.region = dem::Region::box(Vec3::Zero(), Vec3::Constant(L));
        req.sizes = dem::SizeDistribution::fixed(d);
        req.density = 2500.0;
        req.count = count;
        dem::fillRegion(s.particles, req, rng, "test");
    }
    std::normal_distribution<double> nd(0.0, sigmaV);
    for (auto& v : s.particles.v)
        v = Vec3(nd(rng), nd(rng), nd(rng));
    if (spinScale > 0.0)
        for (auto& w : s.particles.omega)
            w = spinScale * Vec3(nd(rng), nd(rng), nd(rng));
}

/// The square [x0, x1] x [y0, y1] at z = 0 cut into nx x ny cells of two triangles each, the
/// diagonals alternating so that edges run in three directions; then turned by `tilt` about y.
inline std::vector<dem::Triangle> tessellatedPlane(double x0, double x1, double y0, double y1,
                                                   int nx, int ny, double tilt = 0.0) {
    const dem::Mat3 R = Eigen::AngleAxisd(tilt, dem::Vec3::UnitY()).toRotationMatrix();
    auto at = [&](int i, int j) {
        return dem::Vec3(R * dem::Vec3(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, 0.0));
    };
    std::vector<dem::Triangle> out;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j) {
            const dem::Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            if ((i + j) % 2 == 0) {
                out.push_back({a, b, c});
                out.push_back({a, c, d});
            } else {
                out.push_back({a, b, d});
                out.push_back({b, c, d});
            }
        }
    return out;
}

/// A sphere released at rest on a plane tilted by theta (gravity -z), on an analytic plane wall
/// or on a tessellated mesh of cells `cell` wide. Returns the simulation ready to step.
inline std::unique_ptr<dem::Simulation> incline(bool mesh, double theta, double mu, double cell) {
    auto s = makeSim(2500.0);
    s->gravity = dem::Vec3(0, 0, -9.81);
    const double kn = 1e5, r = 0.005;
    setLinearLaw(*s, kn, 0.5, mu);
    const dem::Vec3 n(std::sin(theta), 0.0, std::cos(theta)); // the tilted plane's normal
    if (mesh) {
        const int nx = static_cast<int>(std::round(0.6 / cell)), ny = 6;
        s->walls.push_back(std::make_unique<dem::MeshWall>(
            "incline", 1, dem::Motion{},
            dem::TriangleMesh(tessellatedPlane(-0.3, 0.3, -3 * cell, 3 * cell, nx, ny, theta))));
    } else {
        s->walls.push_back(
            std::make_unique<dem::PlaneWall>("incline", 1, dem::Motion{}, dem::Vec3::Zero(), n));
    }
    s->particles.addSphere(0, 0, r, 2500.0, dem::Vec3::Zero());
    // start at rest in normal equilibrium, a little off the cells' symmetry lines
    const double m = s->particles.mass[0];
    const double overlap = m * 9.81 * std::cos(theta) / kn;
    const dem::Vec3 downSlope(std::cos(theta), 0.0, -std::sin(theta)); // along the plane, downhill
    s->particles.x[0] = (r - overlap) * n - 0.2 * downSlope + dem::Vec3(0, 0.37 * cell, 0);
    s->dt = s->minCollisionTime(1.0) / 50.0;
    s->skin = 0.001;
    return s;
}

/// Adds a generated mill (axis along y through the origin, D = 0.3 m) of the given length and
/// lifters to s, turning at omega (rad/s) about +y; wall material 1.
inline void addTurningMill(dem::Simulation& s, double length, const dem::LifterSpec& lifters,
                           double omega) {
    dem::MillSpec m;
    m.diameter = 0.3;
    m.length = length;
    m.axis = dem::Vec3::UnitY();
    m.lifters = lifters;
    const dem::Motion mo = dem::rotationMotion(dem::Vec3::Zero(), dem::Vec3::UnitY(), omega);
    s.walls.push_back(
        std::make_unique<dem::MeshWall>("mill", 1, mo, dem::TriangleMesh(dem::millTriangles(m))));
}

/// The test this process runs, as a name part ("" when it runs them all): ctest runs each test
/// in its own process (gtest's filter names it), two at a time under `ctest -j2`, and two tests
/// of one suite must not share a directory.
inline std::string runningTestTag() {
    std::string f = GTEST_FLAG_GET(filter);
    if (f.empty() || f == "*") return "";
    for (char& c : f)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return f.substr(0, 120) + "_";
}

/// A fresh empty directory under the temp area, one per running test.
inline std::filesystem::path freshDir(const std::string& name) {
    const auto d =
        std::filesystem::temp_directory_path() / ("demfoam_test_" + runningTestTag() + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

/// The whole of a file as a string (empty if it cannot be read).
inline std::string readText(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

/// s quoted for /bin/sh.
inline std::string shellQuote(const std::string& s) {
    std::string r = "'";
    for (char c : s)
        r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
}

/// Runs a shell command; its exit status, or -1 if it did not exit normally.
inline int shell(const std::string& cmd) {
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/// Runs demRun on the case directory dir (`-threads N` when threads > 0), its output in
/// dir/logName. A failed run fails the calling test with that log; returns whether it ran.
inline bool runDemRun(const std::filesystem::path& dir, int threads = 0,
                      const std::string& logName = "log.demRun") {
    std::string cmd = shellQuote(DEM_RUN_EXE) + " " + shellQuote(dir.string());
    if (threads > 0) cmd += " -threads " + std::to_string(threads);
    cmd += " > " + shellQuote((dir / logName).string()) + " 2>&1";
    if (shell(cmd) == 0) return true;
    ADD_FAILURE() << "demRun failed on " << dir << ":\n" << readText(dir / logName);
    return false;
}

/// Runs a study's Python script with Debian's python3 (`args` quoted for the shell), its
/// output in `log` (when given). A failed script fails the calling test with that output;
/// returns whether it ran.
inline bool runPython(const std::filesystem::path& script, const std::vector<std::string>& args,
                      const std::filesystem::path& log = {}) {
    std::string cmd = "/usr/bin/python3 " + shellQuote(script.string());
    for (const auto& a : args)
        cmd += " " + shellQuote(a);
    if (!log.empty()) cmd += " > " + shellQuote(log.string()) + " 2>&1";
    if (shell(cmd) == 0) return true;
    ADD_FAILURE() << script.filename().string() << " failed:\n"
                  << (log.empty() ? std::string() : readText(log));
    return false;
}

/// text with `from` replaced by `to` for each pair (the first occurrence of each); a `from` that
/// is not there fails the calling test, naming `source` (a case file that changed under it).
inline std::string edited(std::string text,
                          const std::vector<std::pair<std::string, std::string>>& subs,
                          const std::string& source) {
    for (const auto& [from, to] : subs) {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << source << " no longer has: " << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return text;
}

/// Copies tutorial `name` (under tutorials/) into a fresh directory, replacing the text `from`
/// by `to` in its dem.yaml (e.g. a shorter endTime; empty `from`: as it is), and runs demRun on
/// it; returns the directory. A failed run fails the calling test with the run's log.
inline std::filesystem::path runTutorialCopy(const std::string& name, const std::string& from = "",
                                             const std::string& to = "") {
    namespace fs = std::filesystem;
    const fs::path src = fs::path(DEM_SOURCE_DIR) / "tutorials" / name;
    std::string tag = name;
    for (char& c : tag)
        if (c == '/') c = '_';
    const fs::path dir = freshDir("tutorial_" + tag);
    std::string yaml = readText(src / "dem.yaml");
    if (!from.empty()) {
        const auto at = yaml.find(from);
        if (at == std::string::npos)
            ADD_FAILURE() << "'" << from << "' not in " << name;
        else
            yaml.replace(at, from.size(), to);
    }
    std::ofstream(dir / "dem.yaml") << yaml;
    runDemRun(dir, 0, "log");
    return dir;
}

} // namespace demtest
