/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "foamMeshView.H"
#include "liggghts_session.h"
#include "soilcfd/errors.hpp"
#include "soilcfd/subcycle.hpp"

#include "IFstream.H"

#include <cstdio>
#include <sys/resource.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::wordList allowedKeywords
({
    "demScript", "voidFraction", "locate", "minPorosity", "ddtPorosity",
    "quietDem", "demLog", "demVariables", "adaptiveCoupling"
});

const Foam::wordList adaptiveKeywords
({
    "minSteps", "maxSteps", "particleCourant", "fluidCourant", "forceChange",
    "porosityChange", "pressureChange", "maxTauRatio", "growth", "events"
});

// A ConfigError from the adapter becomes OpenFOAM's one fatal message; the message
// already names its file (or command) and keyword.
[[noreturn]] void fatal(const std::string& msg)
{
    FatalErrorInFunction << msg.c_str() << Foam::exit(Foam::FatalError);
    std::abort();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::demCoupling::restartFile(const word& timeName) const
{
    const Time& runTime = mesh_.time();
    return runTime.rootPath()/runTime.globalCaseName()/"demRestart"/(timeName + ".restart");
}


void Foam::demCoupling::checkResumed(const fileName& restart) const
{
    const scalar t = mesh_.time().value();
    const scalar dt = dem_->timestep();
    if (dem_->step() == 0)
    {
        fatal
        (
            dict_.get<fileName>("demScript") + ": this run starts at t = "
          + mesh_.time().timeName() + " from " + restart + ", but the script did not"
            " read it (LIGGGHTS is at step 0). Read it when restarted == 1: see README,"
            " Restart"
        );
    }
    if (mag(dem_->time() - t) > 0.5*dt)
    {
        fatal
        (
            restart + ": the DEM state is at t = " + std::to_string(dem_->time())
          + " s, the fluid at t = " + mesh_.time().timeName() + " s"
        );
    }
}


void Foam::demCoupling::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const std::string& where
)
{
    for (const word& key : dict.toc())
    {
        if (!allowed.found(key))
        {
            std::string list;
            for (const word& k : allowed) list += (list.empty() ? "" : ", ") + k;
            fatal(where + ": unknown keyword '" + key + "'; allowed: " + list);
        }
    }
}


void Foam::demCoupling::mapToCells
(
    volScalarField& n,
    volVectorField* F,
    volScalarField* K
)
{
    soilcfd::LocalParticles local = dem_->particles();
    cells_.reset(mesh_.nCells());
    try
    {
        map_->mapParticles(local, cells_, timers_);
    }
    catch (const std::runtime_error& e)
    {
        fatal(std::string(e.what()) + " at t = " + mesh_.time().timeName());
    }
    inFluid_ = label(map_->particlesInFluid());

    soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
    const scalarField& V = mesh_.V();
    scalarField& nI = n.primitiveFieldRef();
    clampedCells_ = 0;
    scalar change = 0;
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
    }
    // What the adaptive interval and the guards see (the first mapping's is not used)
    porosityChange_ = returnReduce(change, maxOp<scalar>());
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
    minPorosity_(dict_.lookupOrDefault<scalar>("minPorosity", 0.1)),
    ddtPorosity_(dict_.lookupOrDefault<Switch>("ddtPorosity", true)),
    inFluid_(0),
    clampedCells_(0),
    steps_(0),
    lastSteps_(0),
    nextSteps_(0),
    demStepsRun_(0),
    resumedSteps_(0),
    limit_(soilcfd::IntervalLimit::MaxSteps),
    porosityChange_(0),
    pressurePeak_(0),
    cellSize_(cbrt(mesh.V().field())),
    minCellSize_(gMin(cellSize_)),
    meshBox_
    {
        {mesh.bounds().min().x(), mesh.bounds().min().y(), mesh.bounds().min().z()},
        {mesh.bounds().max().x(), mesh.bounds().max().y(), mesh.bounds().max().z()}
    }
{
    limitCount_.fill(0);
    checkKeywords(dict_, allowedKeywords, "constant/couplingProperties");
    if (minPorosity_ <= 0 || minPorosity_ >= 1)
    {
        fatal("constant/couplingProperties: minPorosity must be in (0, 1)");
    }

    try
    {
        soilcfd::LiggghtsOptions options;
        options.script = fileName(dict_.get<fileName>("demScript")).expand();
        options.logFile = dict_.lookupOrDefault<fileName>("demLog", "log.liggghts");
        options.quietRuns = dict_.lookupOrDefault<Switch>("quietDem", true);
        if (dict_.found("demVariables"))
        {
            const dictionary& vars = dict_.subDict("demVariables");
            for (const entry& e : vars)
            {
                OStringStream os;
                os.precision(17);
                const ITstream& is = e.stream();
                forAll(is, i)
                {
                    if (i) os << ' ';
                    // Strings go to LIGGGHTS without OpenFOAM's quotes
                    if (is[i].isString()) os << is[i].stringToken().c_str();
                    else os << is[i];
                }
                options.variables.push_back({e.keyword(), os.str()});
            }
        }
        // A run that starts after t = 0 continues from the DEM state written with
        // the fields of its start time.
        const fileName restart = restartFile(mesh.time().timeName());
        const bool resumed = mesh.time().value() > 0;
        if (resumed && !isFile(restart))
        {
            throw soilcfd::ConfigError
            (
                "system/controlDict: the run starts at t = " + mesh.time().timeName()
              + " but there is no DEM state for it (" + restart + "); a run killed while"
                " writing leaves such a time directory: delete it and start again"
            );
        }
        options.variables.push_back({"restarted", resumed ? "1" : "0"});
        options.variables.push_back({"restart_file", resumed ? restart : "none"});
        if (resumed)
        {
            options.logFile += "." + mesh.time().timeName();
        }
        dem_ = soilcfd::startLiggghts(MPI_COMM_WORLD, options);
        dem_->setFluidProperties(rho_, mu_);
        if (resumed)
        {
            checkResumed(restart);
            const fileName state(restart.lessExt() + ".coupling");
            if (isFile(state))
            {
                IFstream is(state);
                const dictionary d(is);
                pressurePeak_ = d.lookupOrDefault<scalar>("pressurePeak", 0.0);
                if (d.found("pressureFloor"))
                {
                    const scalarList f(d.lookup("pressureFloor"));
                    if (f.size() == 3) pressureFloor_.restore({f[0], f[1], f[2]});
                }
                resumedSteps_ = d.lookupOrDefault<label>("nextSteps", 0);
            }
            Info<< "Coupling: resumed at t = " << mesh.time().timeName()
                << " from " << restart << nl;
        }

        const soilcfd::SubCycleSchedule schedule
        (
            dem_->timestep(), dem_->stepsPerCoupling()
        );
        if (mesh.time().controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
        {
            throw soilcfd::ConfigError
            (
                "system/controlDict: adjustTimeStep must be off: the CFD step is fixed to "
                "'every' DEM steps"
            );
        }
        soilcfd::AdaptiveSettings adaptive;
        if (dict_.found("adaptiveCoupling"))
        {
            adaptive = readAdaptive();
            events_ = dict_.subDict("adaptiveCoupling").lookupOrDefault<scalarList>
            (
                "events", scalarList()
            );
            Foam::sort(events_);
            controller_.reset(new soilcfd::IntervalController(adaptive, dem_->timestep()));
            // The first step: deltaT of controlDict (or of the restart time), which
            // must be a whole number of DEM steps within the bounds.
            const scalar ratio = mesh.time().deltaTValue()/dem_->timestep();
            nextSteps_ = label(std::floor(ratio + 0.5));
            if (mag(ratio - nextSteps_) > 1e-6*ratio || nextSteps_ < 1)
            {
                throw soilcfd::ConfigError
                (
                    "system/controlDict: deltaT = " + std::to_string(mesh.time().deltaTValue())
                  + " s is not a whole number of DEM timesteps ("
                  + std::to_string(dem_->timestep()) + " s)"
                );
            }
        }
        else
        {
            schedule.checkCfdTimeStep
            (
                mesh.time().deltaTValue(),
                "system/controlDict: deltaT",
                "'" + dem_->fixCommand() + "' with the DEM timestep"
            );
            nextSteps_ = dem_->stepsPerCoupling();
        }
        if (controller_ && resumedSteps_ > 0)
        {
            // The interval chosen at the restart time (soilFoam starts from controlDict's
            // deltaT otherwise): setFirstTimeStep() hands it to the Time
            nextSteps_ = resumedSteps_;
        }
        lastSteps_ = nextSteps_;
        guards_.reset
        (
            new soilcfd::StabilityGuards
            (
                soilcfd::GuardLimits(), dem_->timestep(), dem_->implicitDrag(),
                bool(controller_), adaptive.minSteps
            )
        );

        const soilcfd::PolyMesh view = meshView(mesh);
        locator_ = soilcfd::makeLocator
        (
            view,
            dict_.lookupOrDefault<word>("locate", "auto"),
            "constant/couplingProperties: locate",
            MPI_COMM_WORLD
        );
        voidFraction_ = soilcfd::VoidFractionRegistry::instance().create
        (
            dict_.lookupOrDefault<word>("voidFraction", "centre"),
            "constant/couplingProperties: voidFraction"
        );
        if (voidFraction_->needsLattice() && !locator_->lattice())
        {
            throw soilcfd::ConfigError
            (
                "constant/couplingProperties: voidFraction '"
              + dict_.lookupOrDefault<word>("voidFraction", "centre")
              + "' needs a mesh that is a uniform box lattice of cells (blockMesh, one block)"
                " and, in parallel, pieces that are boxes of whole cells (decomposePar method"
                " simple with n dividing the cell counts); this mesh or decomposition is not one,"
                " or locate is 'general'. Use centre or divided"
            );
        }
        map_.reset(new soilcfd::CouplingMap(*locator_, *voidFraction_, MPI_COMM_WORLD));

        Info<< "Coupling: " << dem_->fixCommand().c_str() << nl
            << "    model " << soilcfd::toString(dem_->formulation())
            << ", dt_DEM " << dem_->timestep()
            << " s x " << nextSteps_ << " steps = deltaT "
            << nextSteps_*dem_->timestep() << " s";
        if (controller_)
        {
            Info<< ", adaptive within " << adaptive.minSteps << " to "
                << adaptive.maxSteps << " steps";
        }
        Info<< nl
            << "    void fraction "
            << dict_.lookupOrDefault<word>("voidFraction", "centre")
            << ", locate " << locator_->name()
            << ", dn/dt " << (ddtPorosity_ ? "on" : "off")
            << ", particles " << label(dem_->globalCount()) << nl << endl;
    }
    catch (const soilcfd::ConfigError& e)
    {
        fatal(e.what());
    }
}


Foam::demCoupling::~demCoupling()
{}


void Foam::demCoupling::setFirstTimeStep(Time& runTime) const
{
    if (controller_)
    {
        runTime.setDeltaT(nextSteps_*dem_->timestep(), false);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::initialise
(
    volScalarField& n,
    const volVectorField& U,
    const volScalarField& p
)
{
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::DEM);
        dem_->prepare();
    }
    mapToCells(n, nullptr, nullptr);
    sampleFluid(U, n, p);
    // The adaptive interval's pressure change compares with the field of the step before:
    // at a restart that is the field read, as the uninterrupted run had it.
    pressureBefore_ = p.primitiveField();
}


void Foam::demCoupling::evolve
(
    volScalarField& n,
    volVectorField& F,
    volScalarField& K
)
{
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::DEM);
        dem_->run(nextSteps_);
    }
    lastSteps_ = nextSteps_;
    demStepsRun_ += lastSteps_;
    mapToCells(n, &F, &K);
    ++steps_;
    if (clampedCells_ > 0)
    {
        WarningInFunction
            << returnReduce(clampedCells_, sumOp<label>())
            << " cells were fuller than minPorosity " << minPorosity_
            << " at t = " << mesh_.time().timeName()
            << "; n was set to the floor there. Larger cells or voidFraction divided"
            << " avoid it." << endl;
    }
}


void Foam::demCoupling::logStep
(
    const soilcfd::CouplingRates& r,
    const volScalarField& n
)
{
    const scalar nMin = gMin(n.primitiveField());
    const scalar nMax = gMax(n.primitiveField());
    if (Pstream::master())
    {
        // What the exchange saw, against the DEM's own count: with a mesh that covers
        // the DEM domain the two are equal at every step (tests/integration/cloud_churn.sh)
        if (!couplingLog_.valid())
        {
            const Time& runTime = mesh_.time();
            couplingLog_.reset
            (
                new OFstream
                (
                    runTime.rootPath()/runTime.globalCaseName()
                   /("coupling_" + runTime.timeName(runTime.startTime().value()) + ".csv")
                )
            );
            couplingLog_()
                << "t,steps,dem_particles,particles_in_fluid,particle_volume_in_cells,"
                   "particle_courant,fluid_courant,force_change,porosity_change,pressure_change,tau_eff,"
                   "entry_time,min_porosity,max_porosity,kinetic_energy,next_steps,limit,pressure_floor" << nl;
        }
        auto finite = [](scalar x) { return std::isfinite(x) ? x : -1.0; };
        OFstream& os = couplingLog_();
        os.precision(12);
        os  << mesh_.time().value() << ',' << lastSteps_ << ','
            << label(dem_->globalCount()) << ','
            << label(map_->particlesInFluid()) << ',' << map_->volumeInCells() << ','
            << r.particleCourant << ',' << r.fluidCourant << ',' << r.forceChange << ','
            << r.porosityChange << ',' << r.pressureChange << ',' << finite(r.tauEff) << ',' << finite(r.entryTime) << ','
            << nMin << ',' << nMax << ',' << r.kineticEnergy << ',' << nextSteps_ << ','
            << (controller_ ? soilcfd::toString(limit_) : "fixed") << ',' << r.pressureFloor << endl;
    }
}


soilcfd::AdaptiveSettings Foam::demCoupling::readAdaptive() const
{
    const word where("constant/couplingProperties: adaptiveCoupling");
    const dictionary& d = dict_.subDict("adaptiveCoupling");
    checkKeywords(d, adaptiveKeywords, where);
    soilcfd::AdaptiveSettings a;
    a.minSteps = d.lookupOrDefault<label>("minSteps", a.minSteps);
    a.maxSteps = d.lookupOrDefault<label>("maxSteps", a.maxSteps);
    a.particleCourant = d.lookupOrDefault<scalar>("particleCourant", a.particleCourant);
    a.fluidCourant = d.lookupOrDefault<scalar>("fluidCourant", a.fluidCourant);
    a.forceChange = d.lookupOrDefault<scalar>("forceChange", a.forceChange);
    a.porosityChange = d.lookupOrDefault<scalar>("porosityChange", a.porosityChange);
    a.pressureChange = d.lookupOrDefault<scalar>("pressureChange", a.pressureChange);
    a.maxTauRatio = d.lookupOrDefault<scalar>("maxTauRatio", a.maxTauRatio);
    a.growth = d.lookupOrDefault<scalar>("growth", a.growth);
    a.validate(where);
    return a;
}


Foam::label Foam::demCoupling::stepsToNextStop(const label steps) const
{
    // A CFD step must not pass endTime or a write time: it lands on them exactly.
    const Time& rt = mesh_.time();
    const scalar dt = dem_->timestep();
    const scalar t = rt.value();
    label n = steps;
    auto cap = [&](const scalar tStop)
    {
        const label k = label(std::floor((tStop - t)/dt + 0.5));
        if (k >= 1 && k < n) n = k;
    };
    cap(rt.endTime().value());
    const word wc = rt.controlDict().get<word>("writeControl");
    if (wc == "runTime" || wc == "adjustableRunTime")
    {
        const scalar wi = rt.controlDict().get<scalar>("writeInterval");
        const scalar t0 = rt.startTime().value();
        const scalar tWrite = t0 + (std::floor((t - t0)/wi + 1e-6) + 1)*wi;
        const label k = label(std::floor((tWrite - t)/dt + 0.5));
        if (k >= 1 && k <= n)
        {
            n = k;
        }
        else if (n < k && 3*n >= 2*k)
        {
            // OpenFOAM writes at the first step that ends within half its own length of
            // a write time. A step that falls short of landing must end further away
            // than that, or the fields (and the restart) are written there, early, and a
            // run resumed from it counts its write times from there: 1.5 n < k.
            n = max(label(1), (2*k - 1)/3);
        }
    }
    return n;
}


void Foam::demCoupling::control
(
    Time& runTime,
    const volVectorField& U,
    const volScalarField& n,
    const volScalarField& p
)
{
    const scalar dt = dem_->timestep();
    soilcfd::ParticleRateInputs in;
    in.meshBox = meshBox_;
    in.h = minCellSize_;
    in.gravity = dem_->gravity();
    in.rhoFluid = rho_;
    in.interval = lastSteps_*dt;
    soilcfd::CouplingRates r;
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        r = soilcfd::measureParticleRates(dem_->particles(), in, MPI_COMM_WORLD);
        r.fluidCourant = gMax(mag(U.primitiveField())/cellSize_)*in.interval;
        r.porosityChange = porosityChange_;
        if (pressureBefore_.size() == p.primitiveField().size())
        {
            // Relative to the field's size now, but not below a tenth of the largest it
            // has been (a decayed excess pressure needs no relative accuracy: its error
            // counts against the load that caused it) nor below g h (p is kinematic):
            // a drained, hydrostatic state does not look fast.
            const scalar now = gMax(mag(p.primitiveField()));
            pressurePeak_ = max(pressurePeak_, now);
            const scalar scale = max(max(now, 0.1*pressurePeak_), dem_->gravity()*minCellSize_);
            r.pressureChange = gMax(mag(p.primitiveField() - pressureBefore_))/max(scale, VSMALL);
            r.pressureFloor = pressureFloor_.update(in.interval, r.pressureChange);
        }
        pressureBefore_ = p.primitiveField();
    }
    for (const std::string& w : guards_->check(r, lastSteps_, runTime.value()))
    {
        WarningInFunction << w.c_str() << endl;
    }
    if (controller_)
    {
        soilcfd::IntervalChoice c = controller_->next(r, lastSteps_);
        // Events: land on the next one; after one, start again from minSteps
        const scalar t = runTime.value();
        for (const scalar te : events_)
        {
            if (mag(te - t) < 0.5*dt)
            {
                c = {controller_->settings().minSteps, soilcfd::IntervalLimit::Event};
                pressureFloor_.forget();
            }
            else if (te > t)
            {
                const label k = label(std::floor((te - t)/dt + 0.5));
                if (k < c.steps) c = {max(k, label(1)), soilcfd::IntervalLimit::Event};
                break;
            }
        }
        nextSteps_ = stepsToNextStop(c.steps);
        limit_ = c.limit;
        ++limitCount_[label(limit_)];
        runTime.setDeltaT(nextSteps_*dt, false);
    }
    logStep(r, n);
}


void Foam::demCoupling::sampleFluid
(
    const volVectorField& U,
    const volScalarField& n,
    const volScalarField& p
)
{
    soilcfd::LocalParticles local = dem_->particles();
    soilcfd::FluidFields fields;
    fields.U = reinterpret_cast<const double*>(U.primitiveField().cdata());
    fields.porosity = n.primitiveField().cdata();

    // Only model A's particles feel grad p' (in Pa/m): skip it for B.
    tmp<volVectorField> gradP;
    if (dem_->formulation() == soilcfd::Formulation::A)
    {
        soilcfd::Timers::Scope t(timers_, soilcfd::Phase::Forces);
        gradP = rho_*fvc::grad(p);
        fields.gradP = reinterpret_cast<const double*>(gradP().primitiveField().cdata());
    }
    try
    {
        map_->sampleFluid(fields, local, timers_);
    }
    catch (const std::runtime_error& e)
    {
        fatal(std::string(e.what()) + " at t = " + mesh_.time().timeName());
    }
}


Foam::tmp<Foam::volScalarField>
Foam::demCoupling::ddtPorosity(const volScalarField& n) const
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


void Foam::demCoupling::writeRestart()
{
    const fileName file = restartFile(mesh_.time().timeName());
    if (Pstream::master())
    {
        mkDir(file.path());
    }
    dem_->writeRestart(file);
    if (Pstream::master())
    {
        // What the adaptive interval remembers beyond the fields: the pressure's peak
        OFstream os(file.lessExt() + ".coupling");
        os.precision(17);
        const std::array<double, 3> floor = pressureFloor_.state();
        os  << "pressurePeak " << pressurePeak_ << ';' << nl
            << "pressureFloor (" << floor[0] << ' ' << floor[1] << ' ' << floor[2] << ");" << nl
            << "nextSteps " << nextSteps_ << ';' << nl;
    }
}


void Foam::demCoupling::reportCouplingCost(const scalar wallSeconds) const
{
    // The fix's drag at every DEM step is inside LIGGGHTS' time; taken out of it, the
    // coupling's own work against the rest of the run is the overhead measured within one
    // run, at one machine speed (bench/overhead.sh also compares separate runs).
    const soilcfd::StepDragStats st = dem_->stepDragStats();
    const scalar grainSteps = returnReduce(scalar(st.grainSteps), sumOp<scalar>());
    const scalar evaluations = returnReduce(scalar(st.evaluations), sumOp<scalar>());
    using soilcfd::Phase;
    const scalar exchange = timers_.seconds(Phase::Locate) + timers_.seconds(Phase::VoidFraction)
        + timers_.seconds(Phase::Forces) + timers_.seconds(Phase::Exchange);
    const scalar own = st.seconds + exchange;
    const scalar rest = wallSeconds - own;
    char line[256];
    std::snprintf
    (
        line, sizeof line,
        "  of the DEM time, the fix's drag at every step %.3f s (%.1f ns per grain-step,"
        " drag law evaluated at %.1f %% of them)\n"
        "coupling's own work (that drag + locate + void fraction + forces + exchange):"
        " %.3f s, %+.1f %% on the rest of the run\n",
        st.seconds, grainSteps > 0 ? 1e9*st.seconds*Pstream::nProcs()/grainSteps : 0.0,
        grainSteps > 0 ? 100*evaluations/grainSteps : 0.0,
        own, rest > 0 ? 100*own/rest : 0.0
    );
    Info<< line << endl;
    if (Pstream::parRun())
    {
        // Per rank: a rank without particles has neither drag steps nor exchange work.
        std::snprintf
        (
            line, sizeof line,
            "coupling work on this rank: %lld grain-steps, fix drag %.3f s, locate + void"
            " fraction + forces + exchange %.3f s",
            st.grainSteps, st.seconds, exchange
        );
        Pout<< line << endl;
    }
}


void Foam::demCoupling::finish(const scalar wallSeconds) const
{
    // Ranks differ; the master's table is the one shown (its phases add up).
    const scalar demSteps = scalar(demStepsRun_);
    Info<< nl << "Coupled " << steps_ << " CFD steps, "
        << (steps_ ? demSteps/steps_ : 0) << " DEM steps each on average"
        << (controller_ ? " (adaptive)" : "") << nl;
    if (controller_)
    {
        Info<< "    interval set by:";
        for (label k = 0; k < label(soilcfd::IntervalLimit::Count); ++k)
        {
            if (limitCount_[k])
            {
                Info<< ' ' << soilcfd::toString(soilcfd::IntervalLimit(k)) << ' '
                    << limitCount_[k];
            }
        }
        Info<< nl;
    }
    Info<< guards_->summary().c_str()
        << timers_.breakdown(wallSeconds).c_str();
    reportCouplingCost(wallSeconds);
    // Peak resident memory of each rank (both codes and the exchange): it must depend on
    // the rank's own particles and cells, not on the global count.
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    Pout<< "memory: peak resident " << scalar(usage.ru_maxrss)/1024.0 << " MB, "
        << dem_->particles().count << " particles and " << mesh_.nCells()
        << " cells on this rank" << endl;
    if (Pstream::parRun())
    {
        // Per rank, so that imbalance and the neighbourhood's size show.
        const soilcfd::ExchangeTraffic& t = map_->traffic();
        const label perStep = max(steps_, label(1));
        Pout<< "exchange: " << t.neighbours << " neighbour ranks, "
            << t.rebuilds << " neighbourhood updates, "
            << scalar(t.messages)/perStep << " messages and "
            << 8e-3*scalar(t.doubles)/perStep << " kB sent per step, particles "
            << scalar(t.inPlace)/perStep << " in place, "
            << scalar(t.sent)/perStep << " sent per step" << endl;
    }
}


void Foam::demCoupling::shutdown()
{
    map_.reset();
    dem_.reset();
}


// ************************************************************************* //
