/*---------------------------------------------------------------------------*\
Application
    demInterFoam

Description
    Transient CFD-DEM solver for a liquid and a gas with a free surface between them (volume of
    fluid, as interFoam) and DEMFoam's particles in them: slurry pools of wet mills, water on
    wet screens. The particles' fluid fraction eps enters the liquid fraction's transport,
    d(eps alpha)/dt + div(alpha phi) = 0 with phi the superficial flux, continuity
    d(eps)/dt + div(phi) = 0, and the mixture's momentum (model A, as demFoam). The particles
    get drag, pressure force and buoyancy from the mixture at them, and wet contacts where
    they are in liquid (constant/couplingProperties). docs/models/freeSurface.md.

    Parallel: decomposePar, then mpirun -np N demInterFoam -parallel (as demFoam: every rank
    runs the same DEM).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fvOptions.H"
#include "IOmanip.H"
#include "pimpleControl.H"
#include "CMULES.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "zeroGradientFvPatchFields.H"

#include "CouplingSchedule.H"
#include "DemSide.H"
#include "FluidEnergy.H"
#include "FluidFractionRate.H"
#include "ImmersedWalls.H"
#include "PorousWalls.H"
#include "FormDragWalls.H"
#include "FaceReconstruction.H"
#include "ParticleCoupling.H"


int main(int argc, char* argv[])
{
    demfoam::PhaseTimes times;
    argList::addNote
    (
        "Transient CFD-DEM solver: a liquid and a gas with a free surface (VoF), DEMFoam "
        "particles in them"
    );

    #include "setRootCase.H"
    // a time the run was stopped while writing is moved aside before the fields are read
    demfoam::setAsideUnfinishedTimes(args);
    #include "createTime.H"
    #include "createMesh.H"

    pimpleControl pimple(mesh);

    // --- the DEM first: its gravity is the fluid's too
    demfoam::DemSide dem(runTime);
    dem::Simulation& sim = dem.sim();
    const vector gravity = dem.gravity();

    #include "createFields.H"
    #include "createFvOptions.H"

    dem.start();

    demfoam::ParticleCoupling coupling
    (
        mesh, couplingProperties, sim.particles, rho1.value(), gravity
    );
    // the cell fit of face forces (interFoam's fvc::reconstruct, done right:
    // FaceReconstruction.H), the coupling's, from the static mesh alone
    const tensorField& faceFitInv = coupling.faceFit();
    // DEM walls that move through the fluid as solids (couplingProperties' immersedWalls)
    demfoam::ImmersedWalls immersed(mesh, couplingProperties, sim, rho1.value());
    // DEM walls that are porous sheets in the fluid (couplingProperties' porousWalls)
    demfoam::PorousWalls porous(mesh, couplingProperties, sim, coupling.faceFit(), rho1.value());
    // DEM walls below the cells that the fluid flows around (couplingProperties' formDragWalls)
    demfoam::FormDragWalls formDrag
    (
        mesh, couplingProperties, sim, coupling.faceFit(), rho1.value()
    );
    // the fluid's energy books (couplingProperties' fluidEnergy)
    demfoam::FluidEnergy fluidEnergy(mesh, couplingProperties);
    dem.report(runTime.deltaTValue());
    coupling.map(U, mixture.nu()(), &rho);
    coupling.mapped(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
    immersed.apply(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
    porous.apply(phi, voidfractionNext, Ksl, Us, &rho);
    formDrag.apply(phi, voidfractionNext, Ksl, Us, &rho);
    if (!dem.restarted())
    {
        // a fresh start: the particles' void fraction now and one step back
        voidfraction = voidfractionNext;
        voidfraction.oldTime() = voidfractionNext;
        phi = fvc::interpolate(voidfraction)*fvc::flux(U);
        rhoEps = voidfraction*rho;
        rhoEps.oldTime() = rhoEps;
    }

    demfoam::CouplingSchedule schedule(runTime, "demInterFoam", dem, coupling, times, U);

    Info<< "\nStarting time loop\n" << endl;
    times.add(times.start);
    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // the void fraction of the particles' last mapping; its old value is the one before
        voidfraction = voidfractionNext;
        // the walls the DEM moves, as the fluid's boundaries
        dem.moveWallPatches(U, p_rgh.needReference());

        while (pimple.loop())
        {
            #include "alphaEqn.H"
            mixture.correct();
            rho == alpha1*rho1 + alpha2*rho2;
            rhoEps = voidfraction*rho;

            #include "UEqn.H"
            #include "pFactors.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }

        if (schedule.fluidStepDone(U))
        {
            if (immersed.any()) immersed.report(U, p, mixture.mu()());
            fluidEnergy.report
            (
                U, rho, mixture.mu()(), voidfraction, gravity, Ksl, Us
            );
            porous.report(phi, voidfraction);
            if (formDrag.any()) formDrag.report(U, p, mixture.mu()());
            // the pressure force without the hydrostatic part the buoyancy carries:
            // grad p - rho g = grad p_rgh + gh grad rho, as the momentum equation has it
            // the mixture's viscosity, for the loads and for the map after the DEM's steps
            // (the fluid does not change in between)
            const volScalarField nuMixture(mixture.nu());
            coupling.giveLoadsMixture
            (
                schedule.meanU(), fvc::snGrad(p_rgh) + ghf*fvc::snGrad(rho), nuMixture, rho
            );
            schedule.advanceDem();
            coupling.map(U, nuMixture, &rho);
            coupling.mapped(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
            immersed.apply(runTime.deltaTValue(), voidfractionNext, Ksl, Us);
            porous.apply(phi, voidfractionNext, Ksl, Us, &rho);
            formDrag.apply(phi, voidfractionNext, Ksl, Us, &rho);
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
