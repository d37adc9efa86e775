/*---------------------------------------------------------------------------*\
    soilFoam: Foam::couplingReport -- the coupling log and the end-of-run report
\*---------------------------------------------------------------------------*/

#include "couplingReport.H"

#include <cstdio>
#include <sys/resource.h>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingReport::couplingReport
(
    const fvMesh& mesh,
    soilcfd::DemEngine& dem,
    const soilcfd::Timers& timers
)
:
    mesh_(mesh),
    dem_(dem),
    timers_(timers),
    steps_(0),
    demSteps_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::couplingReport::reportCouplingCost(const scalar wallSeconds) const
{
    // The fix's drag at every DEM step is inside LIGGGHTS' time; taken out of it, the
    // coupling's own work against the rest of the run is the overhead measured within one
    // run, at one machine speed (bench/overhead.sh also compares separate runs).
    const soilcfd::StepDragStats st = dem_.stepDragStats();
    const scalar grainSteps = returnReduce(scalar(st.grainSteps), sumOp<scalar>());
    const scalar evaluations = returnReduce(scalar(st.evaluations), sumOp<scalar>());
    using soilcfd::Phase;
    const scalar exchange = timers_.seconds(Phase::Locate) + timers_.seconds(Phase::VoidFraction)
        + timers_.seconds(Phase::Forces) + timers_.seconds(Phase::Exchange);
    const scalar own = st.seconds + exchange;
    const scalar rest = wallSeconds - own;
    // With nve/sphere/soil the loop also integrates: its time holds the half-kick that
    // LIGGGHTS' own integrator would spend in a pass of its own.
    const char* kick = st.withHalfKick ? "; with nve/sphere/soil's half-kick" : "";
    char line[320];
    std::snprintf
    (
        line, sizeof line,
        "  of the DEM time, the fix's drag at every step %.3f s (%.1f ns per grain-step,"
        " drag law evaluated at %.1f %% of them%s)\n"
        "coupling's own work (that drag%s + locate + void fraction + forces + exchange):"
        " %.3f s, %+.1f %% on the rest of the run\n",
        st.seconds, grainSteps > 0 ? 1e9*st.seconds*Pstream::nProcs()/grainSteps : 0.0,
        grainSteps > 0 ? 100*evaluations/grainSteps : 0.0, kick,
        st.withHalfKick ? " and half-kick" : "", own, rest > 0 ? 100*own/rest : 0.0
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingReport::logTraffic(const soilcfd::StepTraffic& s)
{
    // Per rank, in its own processor folder: a rank's traffic, its neighbours and
    // particles show together, and no rank waits for another to write them.
    const Time& runTime = mesh_.time();
    if (!trafficLog_.valid())
    {
        trafficLog_.reset
        (
            new OFstream
            (
                runTime.path()
               /("exchange_" + runTime.timeName(runTime.startTime().value()) + ".csv")
            )
        );
        trafficLog_().precision(12);
        trafficLog_()
            << "t,neighbours,messages,doubles,doubles_bound,particles_sent,"
               "particles_received,particles_own" << nl;
    }
    trafficLog_()
        << runTime.value() << ',' << s.neighbours << ',' << label(s.messages) << ','
        << label(s.doubles) << ',' << label(s.bound) << ',' << label(s.sent) << ','
        << label(s.received) << ',' << label(s.own) << nl;
}


void Foam::couplingReport::logStep
(
    const soilcfd::CouplingDecision& d,
    const label lastSteps,
    const soilcfd::CouplingMap& map,
    const volScalarField& n
)
{
    const scalar nMin = gMin(n.primitiveField());
    const scalar nMax = gMax(n.primitiveField());
    if (Pstream::parRun())
    {
        logTraffic(map.lastStep());
    }
    if (Pstream::master())
    {
        // What the exchange saw, against the DEM's own count: with a mesh that covers
        // the DEM domain the two are equal at every step (tests/integration/cloud_churn.sh)
        if (!log_.valid())
        {
            const Time& runTime = mesh_.time();
            log_.reset
            (
                new OFstream
                (
                    runTime.rootPath()/runTime.globalCaseName()
                   /("coupling_" + runTime.timeName(runTime.startTime().value()) + ".csv")
                )
            );
            log_()
                << "t,steps,dem_particles,particles_in_fluid,particle_volume_in_cells,"
                   "particle_courant,fluid_courant,force_change,porosity_change,pressure_change,tau_eff,"
                   "entry_time,min_porosity,max_porosity,kinetic_energy,next_steps,limit,pressure_floor" << nl;
        }
        auto finite = [](scalar x) { return std::isfinite(x) ? x : -1.0; };
        const soilcfd::CouplingRates& r = d.rates;
        OFstream& os = log_();
        os.precision(12);
        os  << mesh_.time().value() << ',' << lastSteps << ','
            << label(dem_.globalCount()) << ','
            << label(map.particlesInFluid()) << ',' << map.volumeInCells() << ','
            << r.particleCourant << ',' << r.fluidCourant << ',' << r.forceChange << ','
            << r.porosityChange << ',' << r.pressureChange << ',' << finite(r.tauEff) << ',' << finite(r.entryTime) << ','
            << nMin << ',' << nMax << ',' << r.kineticEnergy << ',' << label(d.steps) << ','
            << d.limitName() << ',' << r.pressureFloor << endl;
    }
}


void Foam::couplingReport::finish
(
    const scalar wallSeconds,
    const soilcfd::AdaptiveCoupling& interval,
    const soilcfd::CouplingMap& map
) const
{
    // Ranks differ; the master's table is the one shown (its phases add up).
    const scalar demSteps = scalar(demSteps_);
    Info<< nl << "Coupled " << steps_ << " CFD steps, "
        << (steps_ ? demSteps/steps_ : 0) << " DEM steps each on average"
        << (interval.adaptive() ? " (adaptive)" : "") << nl;
    if (interval.adaptive())
    {
        Info<< "    interval set by:";
        for (label k = 0; k < label(soilcfd::IntervalLimit::Count); ++k)
        {
            if (interval.limitCounts()[k])
            {
                Info<< ' ' << soilcfd::toString(soilcfd::IntervalLimit(k)) << ' '
                    << label(interval.limitCounts()[k]);
            }
        }
        Info<< nl;
    }
    Info<< interval.guards().summary().c_str()
        << timers_.breakdown(wallSeconds).c_str();
    reportCouplingCost(wallSeconds);
    // Peak resident memory of each rank (both codes and the exchange): it must depend on
    // the rank's own particles and cells, not on the global count.
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    Pout<< "memory: peak resident " << scalar(usage.ru_maxrss)/1024.0 << " MB, "
        << dem_.particles().count << " particles and " << mesh_.nCells()
        << " cells on this rank" << endl;
    if (Pstream::parRun())
    {
        // Per rank, so that imbalance and the neighbourhood's size show.
        const soilcfd::ExchangeTraffic& t = map.traffic();
        const label perStep = max(steps_, label(1));
        Pout<< "exchange: " << t.neighbours << " neighbour ranks, "
            << t.rebuilds << " neighbourhood updates, "
            << scalar(t.messages)/perStep << " messages and "
            << 8e-3*scalar(t.doubles)/perStep << " kB sent per step, particles "
            << scalar(t.inPlace)/perStep << " in place, "
            << scalar(t.sent)/perStep << " sent per step" << endl;
    }
}


// ************************************************************************* //
