/*---------------------------------------------------------------------------*\
    soilFoam: Foam::couplingExchange -- the fields and the particles both ways
\*---------------------------------------------------------------------------*/

#include "couplingExchange.H"
#include "couplingFatal.H"
#include "fluidInterpolation.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingExchange::couplingExchange
(
    const fvMesh& mesh,
    soilcfd::DemEngine& dem,
    soilcfd::CouplingMap& map,
    soilcfd::Timers& timers,
    const scalar rho,
    const scalar minPorosity,
    const bool ddtPorosity,
    const word& interpolation
)
:
    mesh_(mesh),
    dem_(dem),
    map_(map),
    timers_(timers),
    rho_(rho),
    minPorosity_(minPorosity),
    ddtPorosity_(ddtPorosity),
    interpolation_(interpolation),
    cellSize_(cbrt(mesh.V().field())),
    inFluid_(0),
    clampedCells_(0),
    clampedReported_(0),
    porosityChange_(0),
    porosityFlicker_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingExchange::mapToCells
(
    volScalarField& n,
    volVectorField* F,
    volScalarField* K
)
{
    soilcfd::LocalParticles local = dem_.particles();
    cells_.reset(mesh_.nCells());
    try
    {
        map_.mapParticles(local, cells_, timers_);
    }
    catch (const std::runtime_error& e)
    {
        // Some of these faults are one rank's own (a particle's), so not collective
        couplingAbort(std::string(e.what()) + " at t = " + mesh_.time().timeName());
    }
    inFluid_ = label(map_.particlesInFluid());

    soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
    const scalarField& V = mesh_.V();
    scalarField& nI = n.primitiveFieldRef();
    clampedCells_ = 0;
    scalar change = 0;
    flicker_.begin(nI.size());
    forAll(nI, c)
    {
        const scalar before = nI[c];
        nI[c] = 1.0 - cells_.particleVolume[c]/V[c];
        if (nI[c] < minPorosity_)
        {
            // Overpacked cell (centre method with cells near the particle size):
            // the floor keeps n^(1-chi) and 1/n finite; counted and reported.
            nI[c] = minPorosity_;
            ++clampedCells_;
        }
        change = max(change, mag(nI[c] - before));
        flicker_.observe(c, before, nI[c]);
    }
    // What the adaptive interval and the guards see (the first mapping's is not used)
    porosityChange_ = returnReduce(change, maxOp<scalar>());
    reduceFlicker();
    n.correctBoundaryConditions();

    if (F)
    {
        vectorField& FI = F->primitiveFieldRef();
        scalarField& KI = K->primitiveFieldRef();
        forAll(FI, c)
        {
            const soilcfd::Vec3 f = cells_.force[c];
            // The fluid gets minus what the particles got: force density on the fluid
            // is -F_p/V; particleForce stores +F_p/V and UEqn subtracts it.
            FI[c] = vector(f.x, f.y, f.z)/V[c];
            KI[c] = cells_.beta[c]/V[c];
        }
        F->correctBoundaryConditions();
        K->correctBoundaryConditions();
    }
}


void Foam::couplingExchange::reportClamped()
{
    // Said the first time, then only when the number of such cells doubles
    const label clamped = returnReduce(clampedCells_, sumOp<label>());
    if (clamped > 2*clampedReported_)
    {
        clampedReported_ = clamped;
        Warning
            << clamped << " cells were fuller than minPorosity " << minPorosity_
            << " at t = " << mesh_.time().timeName()
            << "; n was set to the floor there. Larger cells or voidFraction divided"
            << " avoid it (said again only if their number doubles)." << endl;
    }
}


void Foam::couplingExchange::sampleFluid
(
    const surfaceScalarField& phi,
    const volScalarField& n,
    const volScalarField& p
)
{
    soilcfd::LocalParticles local = dem_.particles();
    soilcfd::FluidFields fields;
    tmp<volVectorField> U;
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        U = fvc::reconstruct(phi)/n;
    }
    fields.U = reinterpret_cast<const double*>(U().primitiveField().cdata());
    fields.porosity = n.primitiveField().cdata();

    // Only model A's particles feel grad p' (in Pa/m): skip it for B.
    tmp<volVectorField> gradP;
    if (dem_.formulation() == soilcfd::Formulation::A)
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        gradP = rho_*fvc::grad(p);
        fields.gradP = reinterpret_cast<const double*>(gradP().primitiveField().cdata());
    }
    autoPtr<fluidInterpolation> sampler;
    if (interpolation_ != "cell")
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        // The reconstructed U extrapolates to the boundary; an interpolation to points
        // needs the boundary's own values (no slip at a wall, the inlet's velocity)
        const volVectorField& Usolved = mesh_.lookupObject<volVectorField>("U");
        forAll(U.ref().boundaryFieldRef(), patchi)
        {
            if (!U().boundaryField()[patchi].coupled())
            {
                U.ref().boundaryFieldRef()[patchi] == Usolved.boundaryField()[patchi];
            }
        }
        sampler.reset
        (
            new fluidInterpolation(interpolation_, U(), n, gradP.valid() ? &gradP() : nullptr)
        );
        fields.sampler = sampler.get();
    }
    try
    {
        map_.sampleFluid(fields, local, timers_);
    }
    catch (const std::runtime_error& e)
    {
        couplingFatal(std::string(e.what()) + " at t = " + mesh_.time().timeName());
    }
}


// The worst flickering cell over all ranks, and its centre from the lowest rank that has it
void Foam::couplingExchange::reduceFlicker()
{
    const label worst = flicker_.worstCell();
    const scalar jump = worst >= 0 ? flicker_.worstJump() : 0;
    porosityFlicker_ = returnReduce(jump, maxOp<scalar>());
    flickerAt_ = soilcfd::Vec3{};
    if (porosityFlicker_ == 0)
    {
        return;
    }
    const label owner = returnReduce
    (
        jump == porosityFlicker_ ? Pstream::myProcNo() : Pstream::nProcs(),
        minOp<label>()
    );
    vector at = Pstream::myProcNo() == owner ? mesh_.C()[worst] : vector::zero;
    reduce(at, sumOp<vector>());
    flickerAt_ = soilcfd::Vec3{at.x(), at.y(), at.z()};
}


void Foam::couplingExchange::rememberPressure(const volScalarField& p)
{
    pressureBefore_ = p.primitiveField();
}


void Foam::couplingExchange::measure
(
    const volVectorField& U,
    const volScalarField& p,
    soilcfd::CouplingStep& step
)
{
    step.maxVelocityPerSize = gMax(mag(U.primitiveField())/cellSize_);
    step.porosityChange = porosityChange_;
    step.porosityFlicker = porosityFlicker_;
    step.flickerAt = flickerAt_;
    step.pressureMeasured = pressureBefore_.size() == p.primitiveField().size();
    if (step.pressureMeasured)
    {
        step.maxPressure = gMax(mag(p.primitiveField()));
        step.maxPressureChange = gMax(mag(p.primitiveField() - pressureBefore_));
    }
    pressureBefore_ = p.primitiveField();
}


Foam::tmp<Foam::volScalarField>
Foam::couplingExchange::ddtPorosity(const volScalarField& n) const
{
    if (ddtPorosity_)
    {
        return fvc::ddt(n);
    }
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject("ddtPorosity", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar("zero", dimless/dimTime, 0)
        )
    );
}


// ************************************************************************* //
