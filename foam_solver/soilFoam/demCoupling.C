/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- constructor and the steps of the algorithm
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "couplingFatal.H"
#include "soilcfd/errors.hpp"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demCoupling::demCoupling
(
    const fvMesh& mesh,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu
)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    rho_(rho.value()),
    mu_(rho.value()*nu.value()),
    restart_(mesh.time()),
    minCellSize_(gMin(cbrt(mesh.V().field()))),
    meshBox_
    {
        {mesh.bounds().min().x(), mesh.bounds().min().y(), mesh.bounds().min().z()},
        {mesh.bounds().max().x(), mesh.bounds().max().y(), mesh.bounds().max().z()}
    }
{
    checkSettings();

    try
    {
        // A run that starts after t = 0 continues from the DEM state written with
        // the fields of its start time.
        const word startName = restart_.restartName();
        const fileName restart = restart_.restartFile(startName);
        const bool resumed = mesh.time().value() > 0;
        if (resumed)
        {
            restart_.verifyRestartPoint(startName);
        }
        dem_ = soilcfd::DemEngineRegistry::instance().create
        (
            "liggghts", "soilFoam: DEM engine", MPI_COMM_WORLD, liggghtsOptions(restart, resumed)
        );
        dem_->setFluidProperties(rho_, mu_);
        report_.reset(new couplingReport(mesh_, *dem_, timers_));
        if (resumed)
        {
            resume(restart);
        }
        setUpInterval(resumed);
        setUpMapping();
        printSetup();
    }
    catch (const soilcfd::ConfigError& e)
    {
        couplingFatal(e.what());
    }
}


Foam::demCoupling::~demCoupling()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::initialise(volScalarField& n, const volScalarField& p)
{
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::DEM);
        dem_->prepare();
    }
    exchange_->mapToCells(n, nullptr, nullptr);
    watchFineCells();
    // The adaptive interval's pressure change compares with the field of the step before:
    // at a restart that is the field read, as the uninterrupted run had it.
    exchange_->rememberPressure(p);
}


void Foam::demCoupling::setFirstTimeStep(Time& runTime) const
{
    if (interval_->adaptive())
    {
        runTime.setDeltaT(interval_->nextSteps()*dem_->timestep(), false);
    }
}


void Foam::demCoupling::warnTimesBetweenSteps(const Time& runTime) const
{
    // At a fixed step the run ends within half a step of endTime: one that falls between
    // two steps ends before it, without the write a user would expect there (with adaptive
    // coupling the steps are its own)
    if (interval_->adaptive())
    {
        return;
    }
    const scalar dt = runTime.deltaTValue();
    const scalar steps = (runTime.endTime().value() - runTime.value())/dt;
    if (steps > 0.5 && mag(steps - std::round(steps)) > 1e-6*steps)
    {
        Info<< nl << "Warning: system/controlDict: endTime " << runTime.endTime().value()
            << " is " << steps << " CFD steps (deltaT " << dt << ") after the start time "
            << runTime.timeName() << ", not a whole number: the run ends at t = "
            << runTime.value() + std::ceil(steps - 0.5 - 1e-9)*dt
            << ", and nothing is written at endTime. Set endTime to a whole number of steps"
               " after the start" << nl << endl;
    }
    // A write interval in seconds writes at the step nearest each multiple of it: one of
    // more than a step that is not a whole number of steps writes at uneven times (1.5
    // steps: after 1, 3, 4, 6, ... steps). Under a step, every step is written.
    const dictionary& control = runTime.controlDict();
    const word writeControl = control.lookupOrDefault<word>("writeControl", "timeStep");
    if (writeControl != "runTime" && writeControl != "adjustableRunTime") return;
    const scalar interval = control.get<scalar>("writeInterval");
    const scalar stepsPerWrite = interval/dt;
    if (stepsPerWrite < 1 || mag(stepsPerWrite - std::round(stepsPerWrite)) <= 1e-6*stepsPerWrite)
    {
        return;
    }
    // The first four write times as Time::writeTime finds them: the time advanced by deltaT
    // at each step, a write when label((t - startTime + deltaT/2)/writeInterval) grows
    const scalar t0 = runTime.startTime().value();
    scalar t = runTime.value();
    label lastIndex = label(((t - t0) + 0.5*dt)/interval);
    DynamicList<scalar> times;
    for (label step = 0; times.size() < 4 && step < 4*label(stepsPerWrite + 2); ++step)
    {
        t += dt;
        const label index = label(((t - t0) + 0.5*dt)/interval);
        if (index > lastIndex)
        {
            times.append(t);
            lastIndex = index;
        }
    }
    Info<< nl << "Warning: system/controlDict: writeInterval " << interval << " is "
        << stepsPerWrite << " CFD steps (deltaT " << dt << "), not a whole number: with"
           " writeControl " << writeControl << " the fields are written at the step"
           " nearest each multiple of it, t =";
    for (const scalar w : times)
    {
        Info<< " " << w;
    }
    Info<< " ..., not every " << interval << " s. Set writeInterval to a whole number"
           " of steps" << nl << endl;
}


void Foam::demCoupling::evolve
(
    volScalarField& n,
    volVectorField& F,
    volScalarField& K
)
{
    const label steps = interval_->beginSubCycle();
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::DEM);
        try
        {
            dem_->run(steps);
        }
        catch (const soilcfd::RunError& e)
        {
            couplingFatal(e.what());
        }
    }
    exchange_->mapToCells(n, &F, &K);
    watchFineCells();
    report_->subCycled(steps);
    exchange_->reportClamped();
}


void Foam::demCoupling::sampleFluid
(
    const surfaceScalarField& phi,
    const volScalarField& n,
    const volScalarField& p
)
{
    exchange_->sampleFluid(phi, n, p);
    // The first sampling names each grain's cell (0: none holds it)
    if (!checkedCover_)
    {
        checkedCover_ = true;
        reportGrainsOutside(dem_->particles());
    }
}


void Foam::demCoupling::control
(
    Time& runTime,
    const volVectorField& U,
    const volScalarField& n,
    const volScalarField& p
)
{
    soilcfd::ParticleRateInputs in;
    in.meshBox = meshBox_;
    in.h = minCellSize_;
    in.gravity = dem_->gravity();
    in.rhoFluid = rho_;
    in.interval = interval_->interval();
    soilcfd::CouplingStep step;
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        step.rates = soilcfd::measureParticleRates(dem_->particles(), in, MPI_COMM_WORLD);
        exchange_->measure(U, p, step);
    }
    step.time = runTime.value();
    step.startTime = runTime.startTime().value();
    step.endTime = runTime.endTime().value();
    step.gravity = in.gravity;
    // Write times are landed on only if they are times
    const word wc = runTime.controlDict().lookupOrDefault<word>("writeControl", "timeStep");
    if (wc == "runTime" || wc == "adjustableRunTime" || wc == "adjustable")
    {
        step.writeInterval = runTime.controlDict().get<scalar>("writeInterval");
    }

    const soilcfd::CouplingDecision d = interval_->decide(step);
    for (const std::string& w : d.warnings)
    {
        Warning<< w.c_str() << endl;
    }
    if (d.adaptive)
    {
        runTime.setDeltaT(d.steps*dem_->timestep(), false);
    }
    report_->logStep(d, interval_->lastSteps(), *map_, n);
}


void Foam::demCoupling::writeRestart()
{
    restart_.writeRestart(*dem_, interval_->stateText());
}


void Foam::demCoupling::finish(const scalar wallSeconds) const
{
    report_->finish(wallSeconds, *interval_, *map_);
}


void Foam::demCoupling::shutdown()
{
    exchange_.reset();
    report_.reset();
    map_.reset();
    dem_.reset();
}


// ************************************************************************* //
