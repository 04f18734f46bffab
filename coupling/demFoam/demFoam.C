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
#include "fvOptions.H"
#include "pimpleControl.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "zeroGradientFvPatchFields.H"

#include "CouplingSchedule.H"
#include "DemSide.H"
#include "FluidFractionRate.H"
#include "ImmersedWalls.H"
#include "PorousWalls.H"
#include "FormDragWalls.H"
#include "ParticleCoupling.H"


int main(int argc, char* argv[])
{
    demfoam::PhaseTimes times;
    argList::addNote("Transient incompressible CFD-DEM solver (OpenFOAM fluid, DEMFoam particles)");

    #include "setRootCase.H"
    // a time the run was stopped while writing is moved aside before the fields are read
    demfoam::setAsideUnfinishedTimes(args);
    #include "createTime.H"
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    #include "createFields.H"
    #include "createFvOptions.H"

    turbulence->validate();

    // --- the DEM: dem.yaml of the (undecomposed) case, started at the fluid's time
    demfoam::DemSide dem(runTime);
    dem::Simulation& sim = dem.sim();
    dem.start();

    demfoam::ParticleCoupling coupling
    (
        mesh, couplingProperties, sim.particles, rhoFluid.value(), dem.gravity()
    );
    // DEM walls that move through the fluid as solids (couplingProperties' immersedWalls)
    demfoam::ImmersedWalls immersed(mesh, couplingProperties, sim, rhoFluid.value());
    // DEM walls that are porous sheets in the fluid (couplingProperties' porousWalls)
    demfoam::PorousWalls porous(mesh, couplingProperties, sim, coupling.faceFit(), rhoFluid.value());
    // DEM walls below the cells that the fluid flows around (couplingProperties' formDragWalls)
    demfoam::FormDragWalls formDrag
    (
        mesh, couplingProperties, sim, coupling.faceFit(), rhoFluid.value()
    );
    dem.report(runTime.deltaTValue());
    coupling.map(U, laminarTransport.nu()());
    coupling.mapped(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
    immersed.apply(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
    porous.apply(phi, voidfractionNext, Ksl, Us);
    formDrag.apply(phi, voidfractionNext, Ksl, Us);
    if (!dem.restarted())
    {
        // a fresh start: the particles' void fraction now and one step back
        voidfraction = voidfractionNext;
        voidfraction.oldTime() = voidfractionNext;
        phi = fvc::interpolate(voidfraction)*fvc::flux(U);
    }

    demfoam::CouplingSchedule schedule(runTime, "demFoam", dem, coupling, times, U);

    Info<< "\nStarting time loop\n" << endl;
    times.add(times.start);
    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // the void fraction of the particles' last mapping; its old value is the one before
        voidfraction = voidfractionNext;
        // the walls the DEM moves, as the fluid's boundaries
        dem.moveWallPatches(U, p.needReference());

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

        if (schedule.fluidStepDone(U))
        {
            if (immersed.any()) immersed.report(U, rhoFluid*p, rhoFluid*turbulence->nuEff()());
            porous.report(phi, voidfraction);
            if (formDrag.any())
            {
                formDrag.report(U, rhoFluid*p, rhoFluid*turbulence->nuEff()());
            }
            coupling.giveLoads(schedule.meanU(), p, turbulence->nuEff()());
            schedule.advanceDem();
            coupling.map(U, laminarTransport.nu()());
            coupling.mapped(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
            immersed.apply(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
            porous.apply(phi, voidfractionNext, Ksl, Us);
            formDrag.apply(phi, voidfractionNext, Ksl, Us);
            times.add(times.map);
        }
        schedule.endOfStep(runTime);
    }

    dem.finish();
    times.add(times.fluid); // the last writes
    times.report(Info);
    Info<< "End\n" << endl;
    return 0;
}
