// Pressure correction with the fluid fraction in continuity, d(eps)/dt + div(eps U) = 0, and
// in the momentum's pressure term: U = HbyA - rAU eps grad p, so the flux of eps U carries
// eps_f (eps rAU)_f.
volScalarField rAU(1.0/UEqn.A());
const surfaceScalarField epsf(fvc::interpolate(voidfraction));
const surfaceScalarField rAUepsf("rAUepsf", epsf*fvc::interpolate(voidfraction*rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
// The old-time part of H (eps_o U_o / dt) enters the flux through the face flux it really had,
// phi_o, not through interpolated cell values (the time-derivative flux correction, in the
// form OpenFOAM's compressible solvers use with rho: here eps): without it an odd-even pattern
// of the cell velocities, invisible to interpolated fluxes, is never damped, and the drag,
// which takes the cell velocity, inherits it.
surfaceScalarField phiHbyA
(
    "phiHbyA",
    epsf*fvc::flux(HbyA)
  + fvc::interpolate(voidfraction*rAU)*fvc::ddtCorr(voidfraction, U, phi)
);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAUepsf, p) == fvc::div(phiHbyA) + fvc::ddt(voidfraction)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

// continuity error of the two-phase form
{
    const volScalarField err(fvc::ddt(voidfraction) + fvc::div(phi));
    Info<< "continuity error (eps form): sum local = "
        << runTime.deltaTValue()*mag(err)().weightedAverage(mesh.V()).value() << endl;
}

p.relax();

// the cell velocity from the face pressure fluxes (not the cell-centre gradient): at the sharp
// eps jumps of a bed's surface a centred gradient decouples neighbouring cells, and the drag,
// which takes the cell velocity, is then wrong there
U = HbyA - rAU*voidfraction*fvc::grad(p);
U.correctBoundaryConditions();
