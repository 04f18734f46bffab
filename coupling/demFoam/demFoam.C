/*---------------------------------------------------------------------------*\
Application
    demFoam

Description
    Transient incompressible CFD-DEM solver (unresolved, PIMPLE/PISO): OpenFOAM's fluid with the
    fluid volume fraction in continuity and momentum (Zhou et al. 2010 set II, "model A"),
    coupled to DEMFoam's DEM, which reads dem.yaml from the case directory. Each fluid step
    (or every couplingInterval of them) the particles are mapped onto the cells, the fluid is
    solved with the momentum exchange split into an implicit part (Ksl) and an explicit part,
    and the DEM runs its own steps up to the fluid's time with the particles' fluid loads
    held. Models are chosen by name in constant/couplingProperties (docs/models/coupling.md).

    Parallel: decomposePar, then mpirun -np N demFoam -parallel. Every rank runs the same DEM
    (on one thread); each maps the particles onto its own cells, and their loads are summed over
    the ranks, so the DEM is identical on all of them. Rank 0 writes the DEM's outputs.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "zeroGradientFvPatchFields.H"

#include "ParticleCoupling.H"

#include "core/Error.hpp"
#include "case/CaseRun.hpp"

#include <chrono>
#include <cstdlib>
#include <memory>

namespace
{
// Wall seconds spent in each part of a coupled run, said at the end: where a run's time goes
// is the first question when it is slow
struct PhaseTimes
{
    using clock = std::chrono::steady_clock;
    clock::time_point mark = clock::now();
    double fluid = 0, dem = 0, map = 0, loads = 0, start = 0;
    // the seconds since the last call, added to `to`
    void add(double& to)
    {
        const clock::time_point now = clock::now();
        to += std::chrono::duration<double>(now - mark).count();
        mark = now;
    }
};
}

int main(int argc, char* argv[])
{
    PhaseTimes times;
    argList::addNote("Transient incompressible CFD-DEM solver (OpenFOAM fluid, DEMFoam particles)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    #include "createFields.H"

    turbulence->validate();

    // --- the DEM: dem.yaml of the (undecomposed) case
    const fileName caseDir = runTime.globalPath();
    std::unique_ptr<dem::Case> demCase;
    try
    {
        demCase = dem::loadCase(std::filesystem::path(static_cast<const std::string&>(caseDir)));
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    dem::Simulation& sim = demCase->sim;
    if (sim.dt > runTime.deltaTValue() * (1 + 1e-9))
    {
        FatalErrorInFunction
            << "the DEM time step " << sim.dt << " s (dem.yaml) is longer than the fluid's "
            << runTime.deltaTValue() << " s (system/controlDict deltaT): the DEM must take at "
            << "least one step per fluid step" << exit(FatalError);
    }
    demCase->control.endTime = runTime.endTime().value();
    dem::RunOptions opt;
    opt.restart = runTime.value() > 0;
    if (Pstream::parRun())
    {
        opt.threads = 1; // every rank runs the same DEM; identical only on one thread each
        if (!Pstream::master())
        {
            opt.quiet = true;
            // the other ranks' DEM outputs and restarts stay in their processor directories
            demCase->dir = std::filesystem::path(static_cast<const std::string&>(runTime.path())) / "dem";
            std::filesystem::create_directories(demCase->dir);
        }
    }
    // Ctrl-C or SIGTERM: finish the DEM's steps to the fluid's time, then write both there
    opt.stopOnSignal = false;
    dem::installStopHandlers();
    dem::CaseRun demRun(*demCase, opt);
    try
    {
        demRun.start();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    if (mag(sim.time() - runTime.value()) > 0.5*sim.dt)
    {
        FatalErrorInFunction
            << "the DEM restarts at time " << sim.time() << " s but the fluid at "
            << runTime.timeName() << " s: start from a time that has both (the DEM writes a "
            << "restart with every fluid write)" << exit(FatalError);
    }

    demfoam::ParticleCoupling coupling
    (
        mesh, couplingProperties, sim.particles, rhoFluid.value(),
        vector(sim.gravity.x(), sim.gravity.y(), sim.gravity.z())
    );
    coupling.map(U, laminarTransport.nu()());
    coupling.checkRelaxation(coupling.interval()*runTime.deltaTValue());
    coupling.setFields(voidfractionNext, Ksl, Us);
    if (!opt.restart)
    {
        // a fresh start: the particles' void fraction now and one step back
        voidfraction = voidfractionNext;
        voidfraction.oldTime() = voidfractionNext;
        phi = fvc::interpolate(voidfraction)*fvc::flux(U);
    }
    Info<< "DEM: " << label(sim.particles.size()) << " particles, dt " << sim.dt
        << " s, " << runTime.deltaTValue()/sim.dt << " DEM steps per fluid step" << nl;
    coupling.report(Info);

    // postProcessing/coupling/<startTime>/coupling.dat, rank 0
    autoPtr<OFstream> couplingDat;
    if (Pstream::master())
    {
        const fileName dir = runTime.globalPath()/"postProcessing"/"coupling"/runTime.timeName();
        mkDir(dir);
        couplingDat.reset(new OFstream(dir/"coupling.dat"));
        couplingDat() << "# " << demfoam::ParticleCoupling::kCouplingColumns << nl;
    }

    volVectorField Umean("Umean", U*0.0); // U over the fluid steps since the last exchange
    label stepsSinceExchange = 0;

    Info<< "\nStarting time loop\n" << endl;
    times.add(times.start);
    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // the void fraction of the particles' last mapping; its old value is the one before
        voidfraction = voidfractionNext;

        while (pimple.loop())
        {
            #include "UEqn.H"
            #include "pFactors.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        Umean += U;
        times.add(times.fluid);
        if (++stepsSinceExchange >= coupling.interval() || !runTime.run())
        {
            Umean /= scalar(stepsSinceExchange);
            coupling.giveLoads(Umean, p, turbulence->nuEff()());
            const vector loss = coupling.fluidDragLoss(Umean);
            Info<< "Momentum exchange: particles gain " << coupling.dragOnParticles()
                << " N, fluid loses " << loss << " N" << endl;
            coupling.writeLine(couplingDat.valid() ? couplingDat.get() : nullptr, Umean);
            if (couplingDat.valid())
            {
                couplingDat().flush();
            }
            Umean *= 0.0;
            stepsSinceExchange = 0;
            times.add(times.loads);

            try
            {
                demRun.advanceTo(runTime.value());
            }
            catch (const std::exception& e)
            {
                FatalErrorInFunction << e.what() << exit(FatalError);
            }
            times.add(times.dem);
            coupling.map(U, laminarTransport.nu()());
            coupling.checkRelaxation(coupling.interval()*runTime.deltaTValue());
            coupling.setFields(voidfractionNext, Ksl, Us);
            coupling.report(Info);
            times.add(times.map);
        }

        // a stop signal on any rank stops all of them, at this time
        label signal = dem::stopSignal();
        reduce(signal, maxOp<label>());
        if (signal && stepsSinceExchange == 0)
        {
            demRun.saveRestart();
            runTime.writeNow();
            demRun.finish();
            Info<< "Stopped by signal " << signal << " at time " << runTime.timeName()
                << ": fluid and DEM written; continue with demFoam (startFrom latestTime)"
                << endl;
            couplingDat.clear();
            // OpenFOAM's exit path reports success whatever main returns: say it ourselves
            std::exit(128 + signal);
        }
        if (runTime.writeTime())
        {
            demRun.saveRestart(); // the DEM restarts from every time the fluid writes
        }
        runTime.write();
        runTime.printExecutionTime(Info);
    }

    demRun.finish();
    times.add(times.fluid); // the last writes
    Info<< "Wall clock (s, rank 0): start " << times.start << ", fluid and writes " << times.fluid
        << ", DEM " << times.dem << ", mapping " << times.map << ", loads " << times.loads
        << nl;
    Info<< "End\n" << endl;
    return 0;
}
