// Momentum of the fluid phase (model A): the fluid fraction eps weights inertia, stress and the
// pressure gradient; drag enters as -Ksl U implicitly and Ksl Us explicitly (per rho).
const volScalarField nuEff(turbulence->nuEff());
const volScalarField KslByRho(Ksl/rhoFluid);

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(voidfraction, U)
  + fvm::div(phi, U)
  - fvm::laplacian(voidfraction*nuEff, U)
  - fvc::div(voidfraction*nuEff*dev2(T(fvc::grad(U))))
 ==
  - fvm::Sp(KslByRho, U)
  + KslByRho*Us
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

if (pimple.momentumPredictor())
{
    // -eps grad p from the face gradients, as the pressure correction takes it (pEqn.H)
    solve(UEqn == -voidfraction*fvc::grad(p));
}
