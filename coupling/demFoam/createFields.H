// Fluid fields of demFoam. p is the kinematic pressure without its hydrostatic part,
// p = (p_abs - rho g.x) / rho: the fluid's own weight is balanced by it, and the particles get
// the buoyancy -rho V g explicitly (ParticleCoupling).
Info<< "Reading field p\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// fluid volume fraction eps: read when restarting (it is the previous step's), else 1
volScalarField voidfraction
(
    IOobject("voidfraction", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
             IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
// what the next step's void fraction will be (the particles' mapping at the end of this one)
volScalarField voidfractionNext("voidfractionNext", voidfraction);

// momentum exchange: -Ksl (U - Us) / rho per unit volume
volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("zero", dimDensity/dimTime, 0.0),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector("zero", dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// flux of eps U
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::interpolate(voidfraction)*fvc::flux(U)
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel laminarTransport(U, phi);
const dimensionedScalar rhoFluid("rho", dimDensity, laminarTransport);

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

IOdictionary couplingProperties
(
    IOobject("couplingProperties", runTime.constant(), mesh, IOobject::MUST_READ,
             IOobject::NO_WRITE)
);
