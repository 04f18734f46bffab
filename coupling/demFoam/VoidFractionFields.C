// ParticleCoupling's void fraction: the mapped solid volume per cell as a fraction, smoothed
// where the void-fraction model asks for it (the OpenFOAM half of the smoothed model; its plain
// half is coupling/models/SmoothedVoidFraction.cpp), and bounded below by alphaMin.
#include "ParticleCoupling.H"

#include "fvm.H"
#include "zeroGradientFvPatchFields.H"

namespace demfoam {

using namespace Foam;

void ParticleCoupling::fillVoidFraction(scalarField& eps) const {
    scalarField s(solid_ / mesh_.V().field());
    const scalar length = voidFraction_->smoothingLength();
    if (length > 0) smooth(s, length);
    eps = max(1.0 - s, alphaMin_);
}

void ParticleCoupling::smooth(scalarField& solid, scalar length) const {
    // one implicit diffusion step, (1 - L^2 lap) s' = s with zero-gradient walls: conserves the
    // total solid volume and spreads a particle larger than its cell over a length L
    volScalarField s(IOobject("solidFractionSmoothing", mesh_.time().timeName(), mesh_,
                              IOobject::NO_READ, IOobject::NO_WRITE, false),
                     mesh_, dimensionedScalar("zero", dimless, 0.0),
                     zeroGradientFvPatchScalarField::typeName);
    s.primitiveFieldRef() = solid;
    s.correctBoundaryConditions();
    const dimensionedScalar L2("L2", dimArea, length * length);
    fvScalarMatrix eqn(fvm::Sp(dimensionedScalar("one", dimless, 1.0), s) - fvm::laplacian(L2, s));
    eqn.source() += solid * mesh_.V().field();
    eqn.solve(mesh_.solverDict("voidFractionSmoothing"));
    solid = s.primitiveField();
}

void ParticleCoupling::setFields(volScalarField& voidfraction, volScalarField& Ksl,
                                 volVectorField& Us) const {
    fillVoidFraction(voidfraction.primitiveFieldRef());
    voidfraction.correctBoundaryConditions();
    Ksl.primitiveFieldRef() = KslV_ / mesh_.V().field();
    Ksl.correctBoundaryConditions();
    forAll(Us, c) Us[c] = KslV_[c] > 0 ? vector(KvV_[c] / KslV_[c]) : vector(Zero);
    Us.correctBoundaryConditions();
}

} // namespace demfoam
