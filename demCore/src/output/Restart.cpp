#include "output/Restart.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <type_traits>
#include <unordered_map>

namespace dem {

namespace fs = std::filesystem;

namespace {

const auto& kMagic = kRestartMagic;

/// Writes straight to the file (a restart is as large as the particle state: no second copy of
/// it in memory).
class Out {
  public:
    explicit Out(const fs::path& file) : f_(std::fopen(file.c_str(), "wb")) {
        if (!f_) throw RunError(std::strerror(errno));
    }
    ~Out() {
        if (f_) std::fclose(f_);
    }
    Out(const Out&) = delete;
    Out& operator=(const Out&) = delete;

    template <class T> void pod(const T& v) { raw(&v, sizeof(T)); }
    template <class T> void vec(const std::vector<T>& v) {
        pod<std::uint64_t>(v.size());
        raw(v.data(), v.size() * sizeof(T));
    }
    void str(const std::string& s) {
        pod<std::uint64_t>(s.size());
        raw(s.data(), s.size());
    }
    void raw(const void* p, std::size_t n) {
        if (n && ok_ && std::fwrite(p, 1, n, f_) != n) ok_ = false, errno_ = errno;
    }
    /// Closes the file; throws if any write failed, saying why (commitFile then puts it on
    /// disk, checking that too).
    void close() {
        if (std::fclose(f_) != 0 && ok_) ok_ = false, errno_ = errno;
        f_ = nullptr;
        if (!ok_) throw RunError(std::strerror(errno_));
    }

  private:
    std::FILE* f_;
    bool ok_ = true;
    int errno_ = 0;
};

/// Reads straight from the file, checking every length against what is left of it.
class In {
  public:
    explicit In(const fs::path& file) : file_(file.string()), f_(file, std::ios::binary) {
        if (!f_) throw RunError("cannot open restart file " + file_);
        std::error_code ec;
        left_ = fs::file_size(file, ec);
        if (ec) throw RunError("cannot read restart file " + file_ + ": " + ec.message());
    }
    template <class T> T pod() {
        T v;
        raw(&v, sizeof(T));
        return v;
    }
    template <class T> std::vector<T> vec() {
        const auto n = pod<std::uint64_t>();
        if (n > left_ / sizeof(T)) corrupt();
        std::vector<T> v(n);
        raw(v.data(), n * sizeof(T));
        return v;
    }
    /// Reads a vector that must have v.size() elements, into v.
    template <class T> void into(std::vector<T>& v) {
        if (pod<std::uint64_t>() != v.size()) corrupt();
        raw(v.data(), v.size() * sizeof(T));
    }
    std::string str() {
        const auto n = pod<std::uint64_t>();
        if (n > left_) corrupt();
        std::string s(n, '\0');
        raw(s.data(), n);
        return s;
    }
    void raw(void* p, std::size_t n) {
        if (n > left_ || !f_.read(static_cast<char*>(p), static_cast<std::streamsize>(n)))
            corrupt();
        left_ -= n;
    }

  private:
    [[noreturn]] void corrupt() const {
        throw RunError(file_ + ": restart file is truncated or corrupt");
    }
    std::string file_;
    std::ifstream f_;
    std::uintmax_t left_ = 0;
};

/// The particle arrays stored as they are, in file order: written by Out (vec), read by In
/// (into), from one list so the two cannot drift apart.
template <class IO, class Store> void scalarAndMotionArrays(IO& io, Store& p) {
    auto each = [&](auto&... arrays) {
        if constexpr (std::is_const_v<Store>)
            (io.vec(arrays), ...);
        else
            (io.into(arrays), ...);
    };
    each(p.type, p.shape, p.radius, p.mass, p.invMass, p.invInertia, p.x, p.v, p.omega);
}

struct WallRecord {
    ParticleId particle;
    std::int32_t wall, element;
    double spring[3];
    double normal[3];
    double damping;
};

struct ContactRecordIO {
    ParticleId a, b;
    double spring[3];
    double damping;
};

} // namespace

std::string describeModels(const Simulation& sim) {
    std::ostringstream s;
    s.precision(17);
    const std::size_t n = sim.materials.size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a; b < n; ++b) {
            const ContactLaw* l = sim.law(static_cast<int>(a), static_cast<int>(b));
            if (!l) continue;
            s << sim.materials[a].name << "-" << sim.materials[b].name << ": " << l->name();
            for (const auto& [k, v] : l->coefficients())
                s << " " << k << "=" << v;
            s << "\n";
        }
    return s.str();
}

namespace {
void writeRestartData(const fs::path& file, const Simulation& sim, const RestartExtras& extras);
}

void writeRestart(const fs::path& dir, const Simulation& sim, const RestartExtras& extras) {
    fs::create_directories(dir);
    char name[64];
    std::snprintf(name, sizeof name, "restart_%010llu.bin",
                  static_cast<unsigned long long>(sim.stepCount()));
    const fs::path tmp = temporaryPathFor(dir / name);
    try {
        writeRestartData(tmp, sim, extras);
    } catch (const RunError& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw RunError("cannot write the restart " + (dir / name).string() + ": " + e.what() +
                       " (a full disk or a file-size limit)");
    }
    commitFile(tmp, dir / name);
    writeFileAtomically(dir / "latest", std::string(name) + "\n");

    // keep the two newest
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string f = e.path().filename().string();
        if (f.rfind("restart_", 0) == 0 && e.path().extension() == ".bin")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (std::size_t k = 0; k + 2 < files.size(); ++k)
        fs::remove(files[k]);
}

namespace {

void writeRestartData(const fs::path& file, const Simulation& sim, const RestartExtras& extras) {
    const ParticleStore& p = sim.particles;
    Out o(file);
    o.raw(kMagic, sizeof kMagic);
    o.str(describeModels(sim));
    o.pod<std::uint64_t>(sim.stepCount());
    o.pod(sim.time());
    o.pod(sim.dt);
    o.pod<std::uint64_t>(sim.materials.size());
    // particles, in their current order
    o.pod<std::int64_t>(p.nextId());
    o.vec(p.id);
    scalarAndMotionArrays(o, p);
    o.vec(p.shapes);
    std::vector<double> q(4 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        q[4 * i] = p.q[i].w(), q[4 * i + 1] = p.q[i].x(), q[4 * i + 2] = p.q[i].y(),
              q[4 * i + 3] = p.q[i].z();
    }
    o.vec(q);
    o.vec(p.force);
    o.vec(p.torque);
    // a coupled run's fluid loads (the force array above includes them)
    o.vec(p.fluidForce);
    o.vec(p.fluidTorque);
    // neighbour list: reference positions reproduce the list exactly
    const NeighbourList& nl = sim.neighbourList();
    o.pod(nl.skin());
    o.vec(nl.referencePositions());
    std::vector<ContactRecordIO> contacts;
    // narrow-phase warm starts; empty when all particles are spheres
    std::vector<NarrowPhaseHint> hints;
    for (const SavedContact& c : nl.saveContacts(p, &hints)) {
        ContactRecordIO r{c.a, c.b, {}, c.history.damping};
        for (int k = 0; k < 3; ++k)
            r.spring[k] = c.history.tangentialSpring[k];
        contacts.push_back(r);
    }
    o.vec(contacts);
    o.vec(hints);
    o.pod(nl.hintTravel());
    std::vector<WallRecord> wr;
    for (const SavedWallContact& c : sim.wallContactList().saveContacts()) {
        WallRecord r{c.particle, c.wall, c.element, {}, {}, c.history.damping};
        for (int k = 0; k < 3; ++k)
            r.spring[k] = c.history.tangentialSpring[k], r.normal[k] = c.normal[k];
        wr.push_back(r);
    }
    o.vec(wr);
    // the collisions being followed (an analysis books each when it ends)
    o.vec(sim.collisionTracker().saveOpen());
    o.pod(sim.tally());
    o.pod(sim.lastSortStep());
    o.pod(sim.wallTravel());
    o.pod(sim.contactStats());
    o.vec(sim.wallForces());
    o.vec(sim.wallTorques());
    std::ostringstream rng;
    rng << sim.rng();
    o.str(rng.str());
    o.pod<std::uint64_t>(extras.size());
    for (const auto& [k, v] : extras) {
        o.str(k);
        o.pod(v);
    }
    o.raw(kMagic, sizeof kMagic); // trailer: a complete file ends with it
    o.close();
}

} // namespace

std::optional<fs::path> newestRestart(const fs::path& dir) {
    std::ifstream in(dir / "latest");
    std::string name;
    if (!(in >> name) || !fs::exists(dir / name)) return std::nullopt;
    return dir / name;
}

fs::path latestRestart(const fs::path& dir) {
    if (auto f = newestRestart(dir)) return *f;
    throw RunError("no restart found in " + dir.string() +
                   " (run without -restart first, or check the restart output settings)");
}

namespace {

/// What a sound particle state has (a restart's arrays are read as they are: a damaged file
/// could hold anything): known materials and shapes, positive finite sizes and masses, finite
/// motion, unit orientations, distinct ids below the next one to be issued.
void checkParticles(const fs::path& file, const ParticleStore& p, std::size_t materials,
                    std::int64_t nextId) {
    auto corrupt = [&](const std::string& what, std::size_t i) {
        throw RunError(file.string() + ": restart file is corrupt (particle " + std::to_string(i) +
                       ": " + what + ")");
    };
    for (const ShapeEntry& s : p.shapes) {
        const ShapeProperties& pr = s.properties;
        if (!s.geometry.problem().empty() || !(pr.volume > 0) || !(pr.boundingRadius > 0) ||
            !pr.principalInertia.allFinite() || !std::isfinite(pr.turningCompliance) ||
            !std::isfinite(pr.volume + pr.boundingRadius + pr.equivalentDiameter))
            throw RunError(file.string() + ": restart file is corrupt (a shape)");
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] < 0 || static_cast<std::size_t>(p.type[i]) >= materials)
            corrupt("material index", i);
        if (p.shape[i] < -1 || p.shape[i] >= static_cast<std::int32_t>(p.shapes.size()))
            corrupt("shape index", i);
        if (!(p.radius[i] > 0 && p.radius[i] < 1e6) || !(p.mass[i] > 0 && p.mass[i] < 1e300) ||
            !(p.invMass[i] >= 0 && p.invMass[i] < 1e300) ||
            !(p.invInertia[i] >= 0 && p.invInertia[i] < 1e300))
            corrupt("size or mass", i);
        if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite() ||
            !p.force[i].allFinite() || !p.torque[i].allFinite() || !p.fluidForce[i].allFinite() ||
            !p.fluidTorque[i].allFinite())
            corrupt("a position, velocity or load that is not a finite number", i);
        if (!(std::abs(p.q[i].norm() - 1.0) < 1e-6)) corrupt("orientation", i);
        if (p.id[i] < 0 || p.id[i] >= nextId) corrupt("id", i);
    }
    std::vector<ParticleId> ids(p.id);
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end())
        throw RunError(file.string() + ": restart file is corrupt (two particles share an id)");
}

/// Every material among the restart's particles meets the others and the walls through a law
/// of the case (a case read afresh checks the same for the particles it makes).
void checkInteractions(const fs::path& file, const ParticleStore& p, const Simulation& sim) {
    const std::string missing = sim.missingLaws(std::set<int>(p.type.begin(), p.type.end()));
    if (!missing.empty())
        throw RunError(file.string() + ": the restart has particles that meet with no " +
                       "interaction in the case: " + missing);
}

} // namespace

double restartFileTime(const fs::path& file) {
    try {
        In in(file);
        char magic[16];
        in.raw(magic, sizeof magic);
        if (std::memcmp(magic, kMagic, sizeof magic) != 0) return std::nan("");
        (void)in.str(); // the models
        (void)in.pod<std::uint64_t>();
        return in.pod<double>();
    } catch (const RunError&) {
        return std::nan("");
    }
}

fs::path restartAt(const fs::path& dir, double time, double tolerance) {
    std::vector<std::pair<double, fs::path>> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string f = e.path().filename().string();
        if (f.rfind("restart_", 0) != 0 || e.path().extension() != ".bin") continue;
        const double t = restartFileTime(e.path());
        if (std::isfinite(t)) found.emplace_back(t, e.path());
    }
    std::sort(found.begin(), found.end());
    for (const auto& [t, f] : found)
        if (std::abs(t - time) <= tolerance) return f;
    std::ostringstream there;
    there.precision(6);
    for (const auto& [t, f] : found)
        there << (there.tellp() > 0 ? ", " : "") << t << " s";
    std::ostringstream at;
    at.precision(6);
    at << time;
    throw RestartNotFound(
        "no DEM restart at " + at.str() + " s in " + dir.string() + " (there are " +
        (found.empty() ? std::string("none") : "restarts at " + there.str()) + ")");
}

void readRestart(const fs::path& file, Simulation& sim, RestartExtras& extras) {
    In in(file);
    char magic[16];
    in.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw RunError(file.string() + ": not a DEMFoam restart file (or another version)");
    const std::string models = in.str();
    if (models != describeModels(sim))
        std::cerr << "Warning: contact models differ from those in " << file.string()
                  << "; continuing with the case file's.\n  restart had:\n"
                  << models;
    const auto step = in.pod<std::uint64_t>();
    const double time = in.pod<double>();
    const double dt = in.pod<double>();
    if (!std::isfinite(time) || !(dt > 0 && dt < 1e300))
        throw RunError(file.string() + ": restart file is corrupt (time or time step)");
    if (dt != sim.dt)
        std::cerr << "Warning: time step changed on restart (" << dt << " -> " << sim.dt
                  << "); the run will not match an uninterrupted one bit for bit.\n";
    if (in.pod<std::uint64_t>() != sim.materials.size())
        throw RunError(file.string() +
                       ": restart has a different number of materials than the case");

    sim.particles = ParticleStore{}; // the case's own particles are replaced: free them first
    ParticleStore p;
    const auto nextId = in.pod<std::int64_t>();
    // straight into the store: no second copy of the particle state
    auto id = in.vec<ParticleId>();
    p.resizeOwned(id.size());
    p.id.swap(id);
    scalarAndMotionArrays(in, p);
    p.shapes = in.vec<ShapeEntry>();
    for (const std::int32_t k : p.shape)
        if (k >= static_cast<std::int32_t>(p.shapes.size()))
            throw RunError(file.string() + ": restart file is corrupt (shape index)");
    const auto q = in.vec<double>();
    if (q.size() != 4 * p.size()) throw RunError(file.string() + ": restart file is corrupt");
    for (std::size_t i = 0; i < p.size(); ++i)
        p.q[i] = Quat(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
    in.into(p.force);
    in.into(p.torque);
    in.into(p.fluidForce);
    in.into(p.fluidTorque);
    checkParticles(file, p, sim.materials.size(), nextId);
    checkInteractions(file, p, sim);
    p.setNextId(nextId);
    sim.particles = std::move(p);

    const double skin = in.pod<double>();
    const auto xRef = in.vec<Vec3>();
    if (!(skin > 0 && skin < 1e300) || xRef.size() != sim.particles.size() ||
        !std::all_of(xRef.begin(), xRef.end(), [](const Vec3& v) { return v.allFinite(); }))
        throw RunError(file.string() + ": restart file is corrupt (neighbour list)");
    const auto contacts = in.vec<ContactRecordIO>();
    const auto hints = in.vec<NarrowPhaseHint>();
    const double hintTravel = in.pod<double>();
    sim.neighbourList().buildFrom(sim.particles, xRef, skin);
    std::vector<SavedContact> saved;
    for (const auto& c : contacts) {
        SavedContact s{c.a, c.b, {}};
        s.history.tangentialSpring = Vec3(c.spring[0], c.spring[1], c.spring[2]);
        s.history.damping = c.damping;
        saved.push_back(s);
    }
    sim.neighbourList().restoreContacts(sim.particles, saved, hints);
    sim.neighbourList().hintTravel() = hintTravel;

    // wall contacts: candidates are found again below, once the walls are in place
    std::vector<SavedWallContact> wallSaved;
    for (const auto& r : in.vec<WallRecord>())
        wallSaved.push_back({r.particle,
                             r.wall,
                             r.element,
                             {Vec3(r.spring[0], r.spring[1], r.spring[2]), r.damping},
                             Vec3(r.normal[0], r.normal[1], r.normal[2])});
    sim.collisionTracker().loadOpen(in.vec<CollisionTracker::OpenCollision>());
    sim.tally() = in.pod<EnergyTally>();
    sim.setLastSortStep(in.pod<std::int64_t>());
    sim.setWallTravel(in.pod<double>());
    const auto stats = in.pod<ContactStats>();
    auto wf = in.vec<Vec3>();
    auto wt = in.vec<Vec3>();
    std::istringstream rng(in.str());
    rng >> sim.rng();
    extras.clear();
    const auto ne = in.pod<std::uint64_t>();
    for (std::uint64_t k = 0; k < ne; ++k) {
        std::string key = in.str();
        extras[key] = in.pod<double>();
    }
    in.raw(magic, sizeof magic);
    if (std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw RunError(file.string() + ": restart file is incomplete");

    sim.setClock(time, step);
    for (auto& wall : sim.walls)
        wall->setTime(time);
    // Built from the current positions: they are within half a skin of the reference ones, so
    // every wall the particles can reach before the next rebuild is a candidate.
    sim.wallContactList().build(sim.particles, sim.walls, skin);
    sim.wallContactList().restoreContacts(std::move(wallSaved));
    sim.restoreStepState(stats, std::move(wf), std::move(wt));
}

} // namespace dem
