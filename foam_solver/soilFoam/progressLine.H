/*---------------------------------------------------------------------------*\
Class
    Foam::progressLine

Description
    One line of progress on the master, about every two seconds of wall time:
    simulated time, percent of the run, wall time, estimated time to go.
    The estimate runs from the time loop's start (begin), so that LIGGGHTS'
    start-up and a dry pre-run (demPreRun) do not count as time per step.

\*---------------------------------------------------------------------------*/

#ifndef progressLine_H
#define progressLine_H

#include "Time.H"
#include <chrono>

namespace Foam
{

class progressLine
{
    const scalar startTime_;
    const scalar endTime_;
    const std::chrono::steady_clock::time_point wallStart_;
    scalar loopStart_;
    scalar lastPrint_;

public:

    explicit progressLine(const Time& runTime)
    :
        startTime_(runTime.value()),
        endTime_(runTime.endTime().value()),
        wallStart_(std::chrono::steady_clock::now()),
        loopStart_(0),
        lastPrint_(-1)
    {}

    //- The time loop starts: the estimate counts from here
    void begin()
    {
        loopStart_ = wallSeconds();
    }

    scalar wallSeconds() const
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - wallStart_
        ).count();
    }

    void update(const Time& runTime, const label inFluid)
    {
        const scalar wall = wallSeconds();
        const bool last = !runTime.run();
        if (!last && wall - lastPrint_ < 2.0) return;
        lastPrint_ = wall;
        const scalar done =
            (runTime.value() - startTime_)/max(endTime_ - startTime_, SMALL);
        const scalar eta = done > 0 ? (wall - loopStart_)*(1 - done)/done : 0;
        Info<< "progress: t = " << runTime.timeName() << " s  "
            << label(100*done + 0.5) << " %  wall " << label(wall) << " s  ETA "
            << label(eta + 0.5) << " s  particles in fluid " << inFluid << endl;
    }
};

} // End namespace Foam

#endif
