/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- after each fluid step: the rates, the guards,
    the next interval (adaptive coupling) and the coupling log
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
    const word wc = rt.controlDict().lookupOrDefault<word>("writeControl", "timeStep");
    if (wc == "runTime" || wc == "adjustableRunTime" || wc == "adjustable")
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::setFirstTimeStep(Time& runTime) const
{
    if (controller_)
    {
        runTime.setDeltaT(nextSteps_*dem_->timestep(), false);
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
        Warning<< w.c_str() << endl;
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


// ************************************************************************* //
