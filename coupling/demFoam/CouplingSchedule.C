#include "CouplingSchedule.H"

#include <cstdlib>

namespace demfoam {

using namespace Foam;

CouplingSchedule::CouplingSchedule(const Time& runTime, const word& solver, DemSide& dem,
                                   ParticleCoupling& coupling, PhaseTimes& times,
                                   const volVectorField& U)
    : solver_(solver), dem_(dem), coupling_(coupling), times_(times), Umean_("Umean", U * 0.0) {
    if (Pstream::master()) {
        const fileName dir =
            runTime.globalPath() / "postProcessing" / "coupling" / runTime.timeName();
        mkDir(dir);
        record_.reset(new OFstream(dir / "coupling.dat"));
        record_() << "# " << ParticleCoupling::kCouplingColumns << nl;
    }
}

bool CouplingSchedule::fluidStepDone(const volVectorField& U) {
    Umean_ += U;
    times_.add(times_.fluid);
    if (++stepsSinceExchange_ < coupling_.interval() && U.time().run()) return false;
    Umean_ /= scalar(stepsSinceExchange_);
    return true;
}

void CouplingSchedule::advanceDem() {
    const vector loss = coupling_.fluidDragLoss(Umean_);
    Info << "Momentum exchange: particles gain " << coupling_.dragOnParticles()
         << " N, fluid loses " << loss << " N" << endl;
    coupling_.writeLine(record_.valid() ? record_.get() : nullptr, Umean_);
    if (record_.valid()) record_().flush();
    Umean_ *= 0.0;
    stepsSinceExchange_ = 0;
    times_.add(times_.loads);
    dem_.advanceTo(Umean_.time().value());
    times_.add(times_.dem);
}

void CouplingSchedule::endOfStep(Time& runTime) {
    // a stop signal on any rank stops all of them, at this time
    const label signal = DemSide::stopSignal();
    if (signal && stepsSinceExchange_ == 0) {
        // the fluid's fields first: a DEM restart at a time says that time is complete
        runTime.writeNow();
        dem_.saveRestart();
        dem_.finish();
        Info << "Stopped by signal " << signal << " at time " << runTime.timeName()
             << ": fluid and DEM written; continue with " << solver_ << " (startFrom latestTime)"
             << endl;
        record_.clear();
        // OpenFOAM's exit path reports success whatever main returns: say it ourselves
        std::exit(128 + signal);
    }
    // The DEM restarts from every fluid write, written after the fluid's fields: a time with
    // a DEM restart is complete, one without was stopped while writing
    // (setAsideUnfinishedTimes moves it aside)
    runTime.write();
    if (runTime.writeTime()) {
        killBeforeRestartIfAsked(runTime);
        dem_.saveRestart();
    }
    runTime.printExecutionTime(Info);
}

} // namespace demfoam
