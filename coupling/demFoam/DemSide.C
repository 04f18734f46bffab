#include "DemSide.H"

#include "core/Error.hpp"

#include "fixedValueFvPatchFields.H"
#include "wallFvPatch.H"

#include <csignal>
#include <cstdlib>
#include <sstream>
#include <sys/types.h>
#include <unistd.h>

namespace demfoam {

using namespace Foam;

namespace {

/// Where this rank's DEM keeps its restarts (DemSide::start: rank 0 the case's, the others
/// their processor directory's)
std::filesystem::path demRestartDir(const Time& runTime) {
    const fileName dir =
        Pstream::parRun() && !Pstream::master() ? runTime.path() / "dem" : runTime.globalPath();
    return std::filesystem::path(static_cast<const std::string&>(dir)) / "restart";
}

bool hasDemRestartAt(const std::filesystem::path& dir, double time, double tolerance) {
    try {
        dem::restartAt(dir, time, tolerance);
        return true;
    } catch (const dem::RestartNotFound&) {
        return false;
    }
}

} // namespace

void setAsideUnfinishedTimes(const argList& args) {
    const Time probe(Time::controlDictName, args);
    if (probe.controlDict().lookupOrDefault<word>("startFrom", "latestTime") != "latestTime" ||
        probe.value() <= 0)
        return;
    // the DEM's time at a fluid write is within a fraction of a fluid step of it
    const scalar tolerance = 0.5 * probe.deltaTValue();
    const std::filesystem::path restarts = demRestartDir(probe);
    instantList times;
    for (const instant& t : probe.times())
        if (t.name() != probe.constant()) times.append(t);
    // the newest complete time here: one with a DEM restart, or the first (the initial state)
    scalar complete = times.empty() ? probe.value() : times.first().value();
    for (label i = times.size() - 1; i > 0; --i)
        if (hasDemRestartAt(restarts, times[i].value(), tolerance)) {
            complete = times[i].value();
            break;
        }
    reduce(complete, minOp<scalar>());
    if (complete >= probe.value() - tolerance) return;
    std::ostringstream moved;
    for (const instant& t : times) {
        if (t.value() <= complete + tolerance) continue;
        const std::filesystem::path from(static_cast<const std::string&>(probe.path() / t.name()));
        std::filesystem::path to = from.string() + ".unfinished";
        for (int n = 2; std::filesystem::exists(to); ++n)
            to = from.string() + ".unfinished" + std::to_string(n);
        std::error_code ec;
        std::filesystem::rename(from, to, ec);
        if (ec)
            FatalErrorInFunction << "the time " << t.name() << " was not finished (no DEM restart "
                                 << "at it) and could not be moved aside to " << to.string()
                                 << ": " << ec.message() << exit(FatalError);
        moved << " " << t.name() << " -> " << to.filename().string();
    }
    WarningInFunction << "the newest time" << (Pstream::parRun() ? "s (on some rank)" : "")
                      << " had no DEM restart: the run was stopped while writing "
                      << "(the DEM's restart is written after the fluid's fields). Moved aside"
                      << (Pstream::parRun() ? " (in every processor*):" : ":") << moved.str().c_str()
                      << ". The run continues from " << complete << " s, the last complete time"
                      << endl;
}

void killBeforeRestartIfAsked(const Time& runTime) {
    static const char* at = std::getenv("DEMFOAM_TEST_KILL_BEFORE_RESTART");
    if (at && *at && runTime.value() >= std::atof(at) - 0.5 * runTime.deltaTValue())
        ::kill(::getpid(), SIGKILL);
}

void PhaseTimes::add(double& to) {
    const clock::time_point now = clock::now();
    to += std::chrono::duration<double>(now - mark).count();
    mark = now;
}

void PhaseTimes::report(Ostream& os) const {
    os << "Wall clock (s, rank 0): start " << start << ", fluid and writes " << fluid << ", DEM "
       << dem << ", mapping " << map << ", loads " << loads << nl;
}

DemSide::DemSide(const Time& runTime) : runTime_(runTime) {
    const fileName caseDir = runTime.globalPath();
    try {
        demCase_ = dem::loadCase(std::filesystem::path(static_cast<const std::string&>(caseDir)));
    } catch (const std::exception& e) {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    const dem::Simulation& s = demCase_->sim;
    if (s.dt > runTime.deltaTValue() * (1 + 1e-9))
        FatalErrorInFunction << "the DEM time step " << s.dt << " s (dem.yaml) is longer than "
                             << "the fluid's " << runTime.deltaTValue()
                             << " s (system/controlDict deltaT): the DEM must take at least one "
                             << "step per fluid step" << exit(FatalError);
    if (s.liquid.on)
        FatalErrorInFunction << demCase_->file.string()
                             << ": 'liquid': in a coupled run the fluid is the liquid; remove "
                             << "this section and set 'wetContacts true;' in "
                             << "constant/couplingProperties for wet contacts" << exit(FatalError);
    demCase_->control.endTime = runTime.endTime().value();
}

vector DemSide::gravity() const {
    const dem::Vec3& g = demCase_->sim.gravity;
    return vector(g.x(), g.y(), g.z());
}

void DemSide::start() {
    dem::RunOptions opt;
    opt.restart = restarted_ = runTime_.value() > 0;
    // the DEM continues from the fluid's start time, which need not be its newest restart
    // (its time at a fluid write is within a fluid step's fraction of it: the DEM is advanced
    // at the exchanges)
    if (opt.restart) {
        opt.restartTime = runTime_.value();
        opt.restartTolerance = 0.5 * runTime_.deltaTValue();
    }
    if (Pstream::parRun()) {
        opt.threads = 1; // every rank runs the same DEM; identical only on one thread each
        if (!Pstream::master()) {
            opt.quiet = true;
            // the other ranks' DEM outputs and restarts stay in their processor directories
            demCase_->dir =
                std::filesystem::path(static_cast<const std::string&>(runTime_.path())) / "dem";
            std::filesystem::create_directories(demCase_->dir);
        }
    }
    // Ctrl-C or SIGTERM: finish the DEM's steps to the fluid's time, then write both there
    opt.stopOnSignal = false;
    dem::installStopHandlers();
    run_ = std::make_unique<dem::CaseRun>(*demCase_, opt);
    try {
        run_->start();
    } catch (const dem::RestartNotFound& e) {
        FatalErrorInFunction
            << "the fluid starts at " << runTime_.timeName() << " s, but " << e.what()
            << ". The DEM writes its restart after the fluid's fields of a time, so "
            << runTime_.timeName() << " was not finished (the run was stopped while "
            << "writing it): remove the time directory " << runTime_.timeName()
            << (Pstream::parRun() ? " (in every processor*)" : "")
            << " and start again from the time before it (startFrom latestTime moves such "
            << "a time aside by itself)"
            << exit(FatalError);
    } catch (const std::exception& e) {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    const dem::Simulation& s = demCase_->sim;
    if (mag(s.time() - runTime_.value()) > max(0.5 * s.dt, 0.5 * runTime_.deltaTValue()))
        FatalErrorInFunction << "the DEM restarts at time " << s.time() << " s but the fluid at "
                             << runTime_.timeName() << " s: start from a time that has both (the "
                             << "DEM writes a restart with every fluid write)" << exit(FatalError);
}

void DemSide::report(scalar deltaT) {
    const dem::Simulation& s = demCase_->sim;
    Info << "DEM: " << label(s.particles.size()) << " particles, dt " << s.dt << " s, "
         << deltaT / s.dt << " DEM steps per fluid step" << nl;
}

void DemSide::advanceTo(scalar t) {
    try {
        run_->advanceTo(t);
    } catch (const std::exception& e) {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}

void DemSide::saveRestart() {
    run_->saveRestart();
}

void DemSide::moveWallPatches(volVectorField& U, bool closed) {
    const dem::Simulation& s = demCase_->sim;
    volVectorField::Boundary& bf = U.boundaryFieldRef();
    forAll(bf, patchi) {
        fvPatchVectorField& pu = bf[patchi];
        // walls only (an inlet of a fixed velocity is not one), with a set velocity
        if (!isA<wallFvPatch>(pu.patch()) || pu.type() != fixedValueFvPatchVectorField::typeName)
            continue;
        for (const auto& w : s.walls) {
            if (w->name() != pu.patch().name()) continue;
            const vectorField& cf = pu.patch().Cf();
            vectorField u(cf.size());
            forAll(cf, facei) {
                const dem::Vec3 v =
                    w->surfaceVelocity(dem::Vec3(cf[facei].x(), cf[facei].y(), cf[facei].z()));
                u[facei] = vector(v.x(), v.y(), v.z());
            }
            if (closed) {
                const vectorField n(pu.patch().nf());
                u -= (u & n) * n;
            }
            pu == u;
            if (!saidPatches_)
                Info << "Fluid patch " << pu.patch().name() << " moves with the DEM wall of the "
                     << "same name" << endl;
        }
    }
    saidPatches_ = true;
}

label DemSide::stopSignal() {
    label signal = dem::stopSignal();
    reduce(signal, maxOp<label>());
    return signal;
}

void DemSide::finish() {
    run_->finish();
}

} // namespace demfoam
