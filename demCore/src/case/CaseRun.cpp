// The run loop behind demRun: start or restart, step, write, report, stop cleanly on signals.
#include "case/CaseRun.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "output/Restart.hpp"
#include "output/SnapshotWriter.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <omp.h>
#include <set>

namespace dem {

namespace fs = std::filesystem;

namespace {
std::atomic<int> gStopSignal{0};
extern "C" void onStopSignal(int sig) {
    gStopSignal.store(sig);
}

/// Next multiple of `interval` strictly after t.
double nextMultiple(double t, double interval) {
    return (std::floor(t / interval * (1 + 1e-12) + 1e-9) + 1.0) * interval;
}
const char* const kShapeKeys[5] = {"shapePairs", "shapeEvaluations", "shapeFallbacks",
                                   "shapeUnresolved", "shapeSkipped"};
} // namespace

void installStopHandlers() {
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
}
int stopSignal() {
    return gStopSignal.load();
}

CaseRun::CaseRun(Case& c, const RunOptions& opt)
    : c(c), sim(c.sim), rc(c.control), opt(opt), log(std::cout),
      snaps(c.dir / "particles", c.control.snapshots) {}

void CaseRun::start() {
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    log.precision(6);

    if (opt.restart) {
        const fs::path f =
            std::isnan(opt.restartTime)
                ? latestRestart(c.dir / "restart")
                : restartAt(c.dir / "restart", opt.restartTime,
                            opt.restartTolerance > 0 ? opt.restartTolerance : 0.5 * sim.dt);
        readRestart(f, sim, extras);
        if (!opt.quiet)
            log << "Restarted from " << f.string() << " at time " << sim.time() << " (step "
                << sim.stepCount() << ")\n";
    } else {
        // a fresh run replaces an earlier run's restarts (as it does its snapshots): a stale
        // file with a larger step would otherwise outlive the new ones
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(c.dir / "restart", ec)) {
            const std::string n = e.path().filename().string();
            if (n == "latest" || n.rfind("restart_", 0) == 0 || n.rfind(".restart_", 0) == 0 ||
                n.rfind(".latest", 0) == 0 || n.rfind("state_", 0) == 0)
                fs::remove(e.path());
        }
        sim.initialise();
        // creation keeps particles apart but does not look at walls: a fill region that leaves
        // the walls starts grains deep inside them, and the run explodes
        const ContactStats& s0 = sim.contactStats();
        if (s0.maxOverlap > 0.05)
            std::cerr << "Warning: at the start " << s0.contacts << " contacts overlap by up to "
                      << 100 * s0.maxOverlap << " % of a diameter (" << s0.wallContacts
                      << " with walls): keep fill regions inside the walls\n";
    }
    overlapSum = extras.count("overlapSum") ? extras["overlapSum"] : 0.0;
    overlapSteps = extras.count("overlapSteps") ? extras["overlapSteps"] : 0.0;
    overlapMax = extras.count("overlapMax") ? extras["overlapMax"] : 0.0;
    // narrow-phase counts of pairs with a non-sphere, over the whole run (restarts included)
    for (int k = 0; k < 5; ++k)
        if (extras.count(kShapeKeys[k])) shapeCount[k] = extras[kShapeKeys[k]];

    for (auto& e : sim.exchanges) {
        if (opt.restart) e->load(extras);
        e->start(sim, c.dir);
    }
    snaps.start(opt.restart, sim.time());
    for (auto& f : rc.functions) {
        f->start(sim, c.dir);
        // analyses that watch the contacts see every step from the next one on
        if (ContactObserver* o = f->contactObserver()) sim.addObserver(o);
        if (opt.restart) f->resumeAt(sim.time());
        if (opt.restart && f->hasState()) {
            const fs::path state = functionStatePath(f->name(), sim.stepCount());
            if (fs::exists(state))
                f->loadState(state, sim);
            else
                std::cerr << "Warning: function '" << f->name() << "' has no saved state in "
                          << state.string() << ": it starts afresh at t = " << sim.time() << "\n";
        }
    }
    if (!opt.restart) {
        writeSnapshot();
        for (auto& f : rc.functions)
            f->maybeExecute(sim, true);
    }

    if (!opt.quiet) {
        log << "Case        " << c.file.string() << "\n"
            << "Particles   " << sim.particles.size() << "\n"
            << "Walls       " << sim.walls.size() << "\n"
            << "Threads     " << omp_get_max_threads() << " (at most one per "
            << sim.minParticlesPerThread << " particles)\n"
            << "t_c         " << rc.collisionTime << " s (shortest binary collision)\n"
            << "dt          " << sim.dt << " s = t_c / " << rc.collisionTime / sim.dt
            << (rc.userTimeStep ? " (from timeStep)" : " (from stepsPerCollision)") << "\n"
            << "End time    " << rc.endTime << " s ("
            << std::llround((rc.endTime - sim.time()) / sim.dt) << " steps)\n"
            << "Models\n"
            << describeModels(sim);
    }
    sayOutputVolume();

    eps = 1e-9 * sim.dt;
    nextSnap = rc.particlesInterval > 0 ? nextMultiple(sim.time(), rc.particlesInterval) : 1e300;
    nextRestart = rc.restartInterval > 0 ? nextMultiple(sim.time(), rc.restartInterval) : 1e300;
    nextLog = rc.logInterval > 0 ? nextMultiple(sim.time(), rc.logInterval) : 1e300;
    wall0 = std::chrono::steady_clock::now();
    step0 = sim.stepCount();
    t0 = sim.time();
    lastTerm = wall0;
}

void CaseRun::sayOutputVolume() const {
    // the snapshots still to come, at the size of the last one written (at today's particle
    // count: inlets make them grow), and the two restarts kept (at the size of the newest one,
    // else about 320 B a particle: measured 304 on a drum, contacts included), against the free
    // space on the case's disk
    if (!(rc.particlesInterval > 0) || snaps.snapshots().empty()) return;
    std::error_code ec;
    const double each =
        static_cast<double>(fs::file_size(c.dir / "particles" / snaps.snapshots().back().file, ec));
    if (ec) return;
    const double more = std::floor((rc.endTime - sim.time()) / rc.particlesInterval + 1e-9);
    double restart = 320.0 * static_cast<double>(sim.particles.size());
    if (const auto newest = newestRestart(c.dir / "restart")) {
        const auto size = fs::file_size(*newest, ec);
        if (!ec) restart = static_cast<double>(size);
    }
    // the wall and field records of functions (wear, wall stresses): each record file's size
    // times the records still to come
    double records = 0.0;
    for (const auto& f : rc.functions)
        if (f->bytesPerRecord() > 0 && f->interval() > 0)
            records +=
                f->bytesPerRecord() * std::floor((rc.endTime - sim.time()) / f->interval() + 1e-9);
    const double total = each * std::max(0.0, more) + 2.0 * restart + records;
    const fs::space_info disk = fs::space(c.dir, ec);
    const double free = ec ? -1.0 : static_cast<double>(disk.available);
    auto mb = [](double b) {
        char t[32];
        std::snprintf(t, sizeof t, "%.4g MB", b / 1e6);
        return std::string(t);
    };
    if (!opt.quiet) {
        log << "Snapshots   " << static_cast<long long>(more) << " more of " << mb(each)
            << (records > 0 ? ", wall records " + mb(records) : std::string())
            << ", and two restarts of about " << mb(restart) << ": about " << mb(total);
        if (free >= 0) log << " (" << mb(free) << " free on the case's disk)";
        log << "\n";
    }
    if (free >= 0 && total > free)
        std::cerr << "Warning: the snapshots, records and restarts to come (about " << mb(total)
                  << ") are more than the " << mb(free) << " free on the disk of " << c.dir.string()
                  << ": raise output.particles.interval, or store less "
                  << "(output.particles precision: single, compression, fields), or the run "
                  << "will stop when it is full\n";
}

fs::path CaseRun::functionStatePath(const std::string& name, std::uint64_t step) const {
    char s[32];
    std::snprintf(s, sizeof s, "_%010llu.txt", static_cast<unsigned long long>(step));
    return c.dir / "restart" / ("state_" + name + s);
}

void CaseRun::writeSnapshot() {
    try {
        snaps.write(sim.particles, sim.time(), sim.stepCount());
    } catch (const RunError& e) {
        throw RunError(e.what() + whatIsIntact());
    }
}

std::string CaseRun::whatIsIntact() const {
    std::string s = "\n  The run stops here at t = " + timeName(sim.time()) + " s. Intact: ";
    const auto newest = newestRestart(c.dir / "restart");
    if (newest)
        s += "the restart restart/" + newest->filename().string();
    else
        s += "no restart yet";
    if (!snaps.snapshots().empty())
        s += ", the snapshots up to t = " + timeName(snaps.snapshots().back().time) +
             " s (particles/particles.xdmf lists them)";
    return s + (newest
                    ? ". Free space (or raise the file-size limit) and continue with -restart."
                    : ". Free space (or raise the file-size limit) and run it again (there is no "
                      "restart to continue from).");
}

void CaseRun::saveRestart() {
    // the functions' states first: the restart file that names them is written last
    fs::create_directories(c.dir / "restart");
    for (const auto& f : rc.functions)
        if (f->hasState()) f->saveState(functionStatePath(f->name(), sim.stepCount()));
    extras["overlapSum"] = overlapSum;
    extras["overlapSteps"] = overlapSteps;
    extras["overlapMax"] = overlapMax;
    for (int k = 0; k < 5; ++k)
        extras[kShapeKeys[k]] = shapeCount[k];
    for (const auto& e : sim.exchanges)
        e->save(extras);
    try {
        writeRestart(c.dir / "restart", sim, extras);
    } catch (const RunError& e) {
        throw RunError(e.what() + whatIsIntact());
    }
    // the functions' states of the restart files that were dropped go too
    std::set<std::string> kept;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(c.dir / "restart", ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("restart_", 0) == 0 && e.path().extension() == ".bin")
            kept.insert(n.substr(8, n.size() - 12)); // the step's digits
    }
    for (const auto& e : fs::directory_iterator(c.dir / "restart", ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("state_", 0) != 0 || e.path().extension() != ".txt" || n.size() < 15) continue;
        if (!kept.count(n.substr(n.size() - 14, 10))) fs::remove(e.path(), ec);
    }
}

bool CaseRun::advanceTo(double tEnd) {
    try {
        return advanceSteps(tEnd);
    } catch (const WriteError& e) {
        // a function's records, an outlet's or a function state that did not fit (a snapshot
        // or restart says what is intact itself, as a RunError)
        throw RunError(e.what() + whatIsIntact());
    }
}

bool CaseRun::advanceSteps(double tEnd) {
    while (sim.time() < tEnd - 0.5 * sim.dt) {
        sim.step();
        const ContactStats& st = sim.contactStats();
        if (st.contacts > 0) {
            overlapSum += st.meanOverlap;
            overlapSteps += 1;
            overlapMax = std::max(overlapMax, st.maxOverlap);
        }
        shapeCount[0] += double(st.shapePairs);
        shapeCount[1] += double(st.shapeEvaluations);
        shapeCount[2] += double(st.shapeFallbacks);
        shapeCount[3] += double(st.shapeUnresolved);
        shapeCount[4] += double(st.shapeSkipped);
        for (auto& f : rc.functions) {
            f->maybeExecute(sim);
            f->adjust(sim);
        }
        const double t = sim.time();
        if (t >= nextSnap - eps) {
            writeSnapshot();
            nextSnap = nextMultiple(t, rc.particlesInterval);
        }
        if (t >= nextRestart - eps) {
            saveRestart();
            nextRestart = nextMultiple(t, rc.restartInterval);
        }
        const auto now = std::chrono::steady_clock::now();
        const double wallS = std::chrono::duration<double>(now - wall0).count();
        const double sps = (sim.stepCount() - step0) / std::max(wallS, 1e-9);
        const bool logNow = t >= nextLog - eps;
        if (logNow || sim.stepCount() % 1000 == 0) {
            const EnergyBudget e = sim.energy();
            if (!std::isfinite(e.total()))
                throw RunError("the run blew up at time " + std::to_string(t) +
                               " (non-finite energy): reduce the time step or check stiffness");
        }
        if (logNow) {
            const EnergyBudget e = sim.energy();
            if (!opt.terminal && !opt.quiet) {
                log << "time " << t << "  steps " << sim.stepCount() << "  steps/s " << sps
                    << "  contacts " << st.contacts << "  meanOverlap " << 100 * st.meanOverlap
                    << "%  maxOverlap " << 100 * st.maxOverlap << "%  KE "
                    << e.translational + e.rotational << " J\n";
            }
            nextLog = nextMultiple(t, rc.logInterval);
        }
        if (opt.terminal && !opt.quiet &&
            std::chrono::duration<double>(now - lastTerm).count() > 0.25) {
            const double eta = (rc.endTime - t) / sim.dt / std::max(sps, 1e-9);
            std::fprintf(stdout, "\r  t = %-10.5g / %-10.5g  %8.0f steps/s  ETA %6.0f s   ", t,
                         rc.endTime, sps, eta);
            std::fflush(stdout);
            lastTerm = now;
        }
        if (const int sig = opt.stopOnSignal ? stopSignal() : 0) {
            saveRestart();
            writeSnapshot();
            sim.closeCollisions();
            for (auto& f : rc.functions)
                f->finish(sim);
            log << "\nStopped by signal " << sig << " at time " << t
                << "; restart written. Continue with: demRun " << c.dir.string() << " -restart\n";
            stoppedBy_ = sig;
            return false;
        }
    }
    return true;
}

int CaseRun::finish() {
    if (opt.terminal && !opt.quiet) std::fprintf(stdout, "\n");

    writeSnapshot();
    saveRestart();
    sim.closeCollisions();
    try {
        for (auto& f : rc.functions)
            f->finish(sim);
    } catch (const WriteError& e) {
        throw RunError(e.what() + whatIsIntact());
    }

    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double steps = static_cast<double>(sim.stepCount() - step0);
    const double meanOverlapPct = overlapSteps > 0 ? 100 * overlapSum / overlapSteps : 0.0;
    if (!opt.quiet) {
        log << "\nEnd\n"
            << "  simulated    " << sim.time() - t0 << " s in " << steps << " steps\n"
            << "  wall time    " << wallS << " s (" << steps / std::max(wallS, 1e-9) << " steps/s, "
            << steps * sim.particles.size() / std::max(wallS, 1e-9) << " particle-steps/s)\n"
            << "  overlap      mean " << meanOverlapPct << " %, max " << 100 * overlapMax
            << " % of diameter\n"
            << "  particles    " << sim.particles.nOwned() << " at the end\n";
        if (shapeCount[0] + shapeCount[4] > 0)
            log << "  narrow phase " << shapeCount[0] + shapeCount[4]
                << " pair-steps with a non-sphere, " << shapeCount[4] << " of them known apart, "
                << shapeCount[1] / std::max(shapeCount[0], 1.0)
                << " support evaluations per pair examined, " << shapeCount[2] << " fell back, "
                << shapeCount[3] << " unresolved\n";
        for (const auto& x : sim.exchanges)
            log << "  " << x->summary(sim) << "\n";
        const EnergyBudget e = sim.energy();
        log << "  energy       kinetic " << e.translational + e.rotational << " J";
        if (sim.trackEnergy)
            log << ", dissipated " << e.tally.dissipated() << " J, wall work " << e.tally.wallWork
                << " J";
        log << "\n";
    }
    // Cleary's band is for the mean overlap of a flowing charge; a resting bed overlaps less,
    // so "too soft" is judged on the mean and "too stiff" only when even the largest overlap
    // stayed below the band.
    if (shapeCount[3] > 0)
        std::cerr << "Warning: " << shapeCount[3] << " superquadric pair contacts were not "
                  << "resolved by the narrow phase (the best direction found was used); see "
                     "docs/models/superquadricContact.md\n";
    const double maxOverlapPct = 100 * overlapMax;
    if (overlapSteps > 0 && (meanOverlapPct > 0.5 || maxOverlapPct < 0.1))
        std::cerr << "Warning: " << (meanOverlapPct > 0.5 ? "mean" : "maximum") << " overlap "
                  << (meanOverlapPct > 0.5 ? meanOverlapPct : maxOverlapPct)
                  << " % of diameter is outside the 0.1-0.5 % band where results do not depend "
                     "on stiffness (Cleary 2009); "
                  << (meanOverlapPct > 0.5 ? "raise" : "you may lower")
                  << " the stiffness (or use 'targetOverlap').\n";
    return 0;
}

int runCase(Case& c, const RunOptions& opt) {
    CaseRun run(c, opt);
    run.start();
    if (!run.advanceTo(c.control.endTime)) return 128 + run.stoppedBy();
    return run.finish();
}

} // namespace dem
