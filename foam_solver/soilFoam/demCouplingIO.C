/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- restart points and the end-of-run report
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "couplingFatal.H"

#include <cstdio>
#include <sys/resource.h>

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
        couplingFatal
        (
            dict_.get<fileName>("demScript") + ": this run starts at t = "
          + mesh_.time().timeName() + " from " + restart + ", but the script did not"
            " read it (LIGGGHTS is at step 0). Read it when restarted == 1: see README,"
            " Restart"
        );
    }
    if (mag(dem_->time() - t) > 0.5*dt)
    {
        couplingFatal
        (
            restart + ": the DEM state is at t = " + std::to_string(dem_->time())
          + " s, the fluid at t = " + mesh_.time().timeName() + " s"
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


// ************************************************************************* //
