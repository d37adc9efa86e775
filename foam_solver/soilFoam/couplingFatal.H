/*---------------------------------------------------------------------------*\
Function
    Foam::couplingFatal, Foam::couplingAbort

Description
    A ConfigError from the adapter (or a check of soilFoam's own) becomes one
    fatal message; the message already names its file (or command) and
    keyword, so it is printed without OpenFOAM's source location.

    couplingFatal: every rank has met the same fault (the case's files, a
    collective check): the message is printed once, by rank 0, and every rank
    stops with exit status 1.
    couplingAbort: a fault of this rank only: its message, then MPI_Abort.

\*---------------------------------------------------------------------------*/

#ifndef couplingFatal_H
#define couplingFatal_H

#include "error.H"
#include "IOstreams.H"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace Foam
{

namespace couplingFatalDetail
{

inline void print(const std::string& msg, const bool withRank)
{
    // Whatever stdout holds (progress, LIGGGHTS' output) comes before the message
    std::fflush(stdout);
    std::string text = "\n--> FOAM FATAL ERROR: \n" + msg + "\n\nFOAM exiting\n\n";
    if (withRank)
    {
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        text = "[" + std::to_string(rank) + "] " + text;
    }
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
}

inline bool mpiRunning()
{
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised && !finalised;
}

} // End namespace couplingFatalDetail


[[noreturn]] inline void couplingFatal(const std::string& msg)
{
    int rank = 0;
    if (couplingFatalDetail::mpiRunning())
    {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    }
    if (rank == 0)
    {
        couplingFatalDetail::print(msg, false);
    }
    std::fflush(stdout);
    if (couplingFatalDetail::mpiRunning())
    {
        MPI_Finalize();
    }
    std::exit(1);
}


[[noreturn]] inline void couplingAbort(const std::string& msg)
{
    const bool mpi = couplingFatalDetail::mpiRunning();
    int ranks = 1;
    if (mpi)
    {
        MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    }
    couplingFatalDetail::print(msg, ranks > 1);
    if (mpi && ranks > 1)
    {
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    std::exit(1);
}

} // End namespace Foam

#endif

// ************************************************************************* //
