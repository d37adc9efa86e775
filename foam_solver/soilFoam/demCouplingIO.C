/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- restart points and the end-of-run report
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "couplingFatal.H"
#include "soilcfd/durable_file.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/restart_manifest.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/resource.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// How messages name the restart folder: relative to the case, where the user looks
const std::string shownFolder("demRestart");

// A restart point's problem, found on the master, stops every rank with the same message.
void agreeOrFail(std::string problem)
{
    Foam::string shared(problem);
    Foam::Pstream::scatter(shared);
    if (!shared.empty())
    {
        Foam::couplingFatal(shared);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::demCoupling::restartFolder() const
{
    const Time& runTime = mesh_.time();
    return runTime.rootPath()/runTime.globalCaseName()/"demRestart";
}


Foam::fileName Foam::demCoupling::restartFile(const word& timeName) const
{
    return restartFolder()/(timeName + ".restart");
}


Foam::word Foam::demCoupling::restartName() const
{
    // OpenFOAM writes a time with more digits than timePrecision asks when it must (to tell
    // two times apart), but names the start time with timePrecision's: the restart point is
    // found by its time's value.
    const scalar t = mesh_.time().value();
    for (const std::string& name : soilcfd::restartPointTimes(restartFolder()))
    {
        if (mag(readScalar(IStringStream(name)()) - t) <= 1e-9*max(mag(t), VSMALL))
        {
            return name;
        }
    }
    return mesh_.time().timeName();
}


std::string Foam::demCoupling::resumeAdvice(const word& timeName) const
{
    const scalar t = readScalar(IStringStream(timeName)());
    const std::string timeDir =
        Pstream::parRun() ? "processor*/" + timeName : std::string(timeName);
    for (const std::string& earlier : soilcfd::restartPointTimes(restartFolder()))
    {
        if
        (
            readScalar(IStringStream(earlier)()) < t
         && isDir(mesh_.time().path()/earlier)
         && soilcfd::restartPointProblem(restartFolder(), shownFolder, earlier).empty()
        )
        {
            return "resume from t = " + earlier + ", the latest complete restart point"
                " before it: delete the time directory " + timeDir + " (and any later"
                " one) so that startFrom latestTime takes " + earlier + ", or set"
                " 'startFrom startTime; startTime " + earlier + ";' in system/controlDict";
        }
    }
    return "there is no complete earlier restart point: start again from t = 0"
        " ('startFrom startTime; startTime 0;' in system/controlDict, or delete the"
        " time directories after 0)";
}


void Foam::demCoupling::verifyRestartPoint(const word& timeName)
{
    std::string problem;
    if (Pstream::master())
    {
        problem = soilcfd::restartPointProblem
        (
            restartFolder(), shownFolder, timeName, &resumedFrom_
        );
        if (!problem.empty())
        {
            problem = "the run starts at t = " + timeName + " (system/controlDict:"
                " startFrom), but its restart point cannot be used: " + problem
              + ". What to do: " + resumeAdvice(timeName);
        }
    }
    Foam::string shared(problem);
    Pstream::scatter(shared);
    if (!shared.empty())
    {
        throw soilcfd::ConfigError(shared);
    }
    // Every rank checks the DEM against the manifest after reading (checkResumed)
    if (!Pstream::master())
    {
        resumedFrom_ = soilcfd::readManifest
        (
            soilcfd::restartPointFiles(restartFolder(), timeName).manifest,
            shownFolder + "/" + timeName + ".manifest"
        );
    }
}


void Foam::demCoupling::checkResumed(const fileName& restart) const
{
    const word timeName = restart.nameLessExt();
    const std::string shown = shownFolder + "/" + timeName + ".restart";
    // Only on failure: it reads the earlier restart points
    auto whatToDo = [&]() { return ". What to do: " + resumeAdvice(timeName); };
    const scalar t = mesh_.time().value();
    const scalar dt = dem_->timestep();
    if (dem_->step() == 0)
    {
        couplingFatal
        (
            dict_.get<fileName>("demScript") + ": this run starts at t = "
          + timeName + " from " + restart + ", but the script did not"
            " read it (LIGGGHTS is at step 0). Read it when restarted == 1: see README,"
            " Restart"
        );
    }
    if (dem_->globalCount() != resumedFrom_.grains)
    {
        couplingFatal
        (
            shown + ": LIGGGHTS has " + std::to_string(dem_->globalCount())
          + " grains after reading it, the manifest records "
          + std::to_string(resumedFrom_.grains) + ": the script creates or deletes"
            " grains when restarted == 1 (its create_atoms and insertions must be"
            " skipped then: README, Restart), or the restart point is another run's"
          + whatToDo()
        );
    }
    if (dem_->step() != resumedFrom_.demStep)
    {
        couplingFatal
        (
            shown + ": LIGGGHTS is at step " + std::to_string(dem_->step())
          + " after reading it, the manifest records step "
          + std::to_string(resumedFrom_.demStep) + ": the script runs or resets"
            " the steps when restarted == 1 (run, reset_timestep)" + whatToDo()
        );
    }
    if (mag(dem_->time() - t) > 0.5*dt || mag(resumedFrom_.demTime - t) > 0.5*dt)
    {
        couplingFatal
        (
            shown + ": the DEM state is at t = " + std::to_string(dem_->time())
          + " s (the manifest records " + std::to_string(resumedFrom_.demTime)
          + " s), the fluid at t = " + timeName + " s: the script's timestep differs"
            " from the run that wrote it" + whatToDo()
        );
    }
}


std::string Foam::demCoupling::couplingStateText() const
{
    // What the adaptive interval remembers beyond the fields: the pressure's peak
    OStringStream os;
    os.precision(17);
    const std::array<double, 3> floor = pressureFloor_.state();
    os  << "pressurePeak " << pressurePeak_ << ';' << nl
        << "pressureFloor (" << floor[0] << ' ' << floor[1] << ' ' << floor[2] << ");" << nl
        << "nextSteps " << nextSteps_ << ';' << nl;
    return os.str();
}


void Foam::demCoupling::commitRestartPoint(const word& timeName) const
{
    const std::string folder = restartFolder();
    const soilcfd::RestartPointFiles files = soilcfd::restartPointFiles(folder, timeName);
    const std::string shown = shownFolder + "/" + timeName;
    const std::string written = soilcfd::temporaryName(files.restart);

    // LIGGGHTS does not check its writes: a full disk leaves a short file, silently.
    if (soilcfd::fileSystemFull(folder))
    {
        throw soilcfd::FileError
        (
            shown + ".restart: the file system holding " + shownFolder + "/ is full"
            " after LIGGGHTS wrote it (" + std::strerror(ENOSPC) + "), so the file is"
            " most likely cut short"
        );
    }
    soilcfd::RestartManifest m;
    m.cfdTime = timeName;
    m.demTime = dem_->time();
    m.demStep = dem_->step();
    m.grains = dem_->globalCount();
    m.restart = {timeName + ".restart", soilcfd::digestFile(written, shown + ".restart")};
    if (m.restart.digest.bytes == 0)
    {
        throw soilcfd::FileError(shown + ".restart: LIGGGHTS wrote an empty file");
    }
    const std::string coupling = couplingStateText();
    m.coupling = {timeName + ".coupling", soilcfd::digestText(coupling)};
    soilcfd::writeDurably(files.coupling, coupling, shown + ".coupling");
    soilcfd::commitDurably(written, files.restart, shown + ".restart");
    // Last: the restart point exists from here on
    soilcfd::writeDurably(files.manifest, soilcfd::manifestText(m), shown + ".manifest");
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCoupling::writeRestart()
{
    const word timeName = mesh_.time().timeName();
    const soilcfd::RestartPointFiles files =
        soilcfd::restartPointFiles(restartFolder(), timeName);
    const std::string shown = shownFolder + "/" + timeName;
    const std::string afterFailure =
        ". No restart point was written for t = " + timeName + " (its time directory"
        " has the fields but no DEM state); the run stops here. Make room or make "
      + shownFolder + "/ writable, then ";

    // The manifest vouches for the fields too: they are on disk before it is written,
    // also after a power cut (each rank syncs its own time directory).
    {
        std::string problem;
        try
        {
            const std::string shownTimeDir =
                Pstream::parRun()
              ? "processor" + std::to_string(Pstream::myProcNo()) + "/" + timeName + "/"
              : timeName + "/";
            soilcfd::syncTree(mesh_.time().timePath(), shownTimeDir);
        }
        catch (const soilcfd::FileError& e)
        {
            problem = e.what() + afterFailure + resumeAdvice(timeName);
        }
        if (returnReduce(!problem.empty(), orOp<bool>()))
        {
            couplingFatal
            (
                problem.empty()
              ? "the fields of t = " + timeName + " could not be synced to disk on"
                " another rank (its message says why)" + afterFailure
              + resumeAdvice(timeName)
              : problem
            );
        }
    }

    // LIGGGHTS stops the process without a usable message if it cannot open its file,
    // so the folder is proved first. A restart point of this time left by an earlier
    // run is replaced: its manifest goes first, so it never vouches for the new files.
    std::string problem;
    if (Pstream::master())
    {
        try
        {
            soilcfd::checkWritableFolder(restartFolder(), shownFolder + "/");
            soilcfd::removeDurably(files.manifest, shown + ".manifest");
        }
        catch (const soilcfd::FileError& e)
        {
            problem = e.what() + afterFailure + resumeAdvice(timeName);
        }
    }
    agreeOrFail(problem);

    dem_->writeRestart(soilcfd::temporaryName(files.restart));

    if (Pstream::master())
    {
        try
        {
            commitRestartPoint(timeName);
        }
        catch (const soilcfd::FileError& e)
        {
            // Nothing of this time may look like a result
            soilcfd::removeIfPresent(soilcfd::temporaryName(files.restart));
            soilcfd::removeIfPresent(soilcfd::temporaryName(files.coupling));
            soilcfd::removeIfPresent(soilcfd::temporaryName(files.manifest));
            soilcfd::removeIfPresent(files.restart);
            soilcfd::removeIfPresent(files.coupling);
            problem = e.what() + afterFailure + resumeAdvice(timeName);
        }
    }
    agreeOrFail(problem);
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
