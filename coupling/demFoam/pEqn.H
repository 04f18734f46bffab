// Pressure correction with the fluid fraction in continuity, d(eps)/dt + div(eps U) = 0, and
// in the momentum's pressure term: U = HbyA - rAU eps grad p, so the flux of eps U carries
// eps_f^2 rAU_f.
volScalarField rAU(1.0/UEqn.A());
const surfaceScalarField epsf(fvc::interpolate(voidfraction));
const surfaceScalarField rAUepsf("rAUepsf", epsf*fvc::interpolate(voidfraction*rAU));
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField phiHbyA("phiHbyA", epsf*fvc::flux(HbyA));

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

U = HbyA - rAU*voidfraction*fvc::grad(p);
U.correctBoundaryConditions();
