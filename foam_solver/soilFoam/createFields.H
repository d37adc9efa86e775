Info<< "Reading transportProperties\n" << endl;

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

// Kinematic viscosity and density of the pore fluid, checked first: a viscosity of 0 or
// a density of 0 would divide by zero in the drag
try
{
    caseChecks::checkNoDuplicates
    (
        transportProperties.objectPath(), "constant/transportProperties"
    );
    caseChecks::checkTransportProperties(transportProperties);
}
catch (const soilcfd::ConfigError& e)
{
    couplingFatal(e.what());
}
const dimensionedScalar nu(caseChecks::readProperty(transportProperties, "nu", dimViscosity, "m^2/s"));
const dimensionedScalar rho(caseChecks::readProperty(transportProperties, "rho", dimDensity, "kg/m^3"));

// Before the fields: a resumed run checks its restart point first. A kill while the fields
// were written leaves them cut short and no restart point; the message then says which
// time to resume from, instead of naming a missing field.
//
// The run's wall clock starts with LIGGGHTS (reading its script, its first setup), so that
// the breakdown's phases add up to the total.
progressLine progress(runTime);

Info<< "Starting LIGGGHTS (constant/couplingProperties)\n" << endl;
demCoupling coupling(mesh, rho, nu);

Info<< "Reading field p (kinematic, hydrostatic part removed)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U (interstitial velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// Dimensions written in the files that the equations would only trip over later, with a
// stack trace and no file named
caseChecks::checkFieldDimensions(p, dimPressure/dimDensity, "m^2/s^2: p is the kinematic excess pore pressure p'/rho");
caseChecks::checkFieldDimensions(U, dimVelocity, "m/s: U is the interstitial velocity");

// Porosity n: written for ParaView, computed from the particles (never read).
volScalarField porosity
(
    IOobject("porosity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
porosity.oldTime();   // keep n at the previous step for dn/dt

// Momentum exchange: drag of the particles of each cell, interval-averaged [N]
// (written as the force density on the fluid, see demCoupling::evolve)
volVectorField particleForce
(
    IOobject("particleForce", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector("zero", dimForce/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// Implicit drag coefficient K = sum beta / V_cell [kg/m^3/s]
volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("zero", dimDensity/dimTime, 0.0),
    zeroGradientFvPatchScalarField::typeName
);

// Particles at the start: porosity
coupling.initialise(porosity, p);
porosity.oldTime() = porosity;

// Superficial volumetric flux n U . S
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::interpolate(porosity)*fvc::flux(U)
);

// The fluid state the particles see in the first sub-cycle (on a restart, from the fluxes
// read, as the uninterrupted run had it)
coupling.sampleFluid(phi, porosity, p);

// Model A puts n in front of grad p and in the viscous term; B does not.
const bool modelA = (coupling.formulation() == soilcfd::Formulation::A);

// Factor 1 in the terms that carry n only in model A
const volScalarField unity
(
    IOobject("unity", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1.0)
);
const surfaceScalarField unityf("unityf", fvc::interpolate(unity));

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());
