/*---------------------------------------------------------------------------*\
Function
    Foam::couplingFatal

Description
    A ConfigError from the adapter (or a check of soilFoam's own) becomes
    OpenFOAM's one fatal message; the message already names its file (or
    command) and keyword.

\*---------------------------------------------------------------------------*/

#ifndef couplingFatal_H
#define couplingFatal_H

#include "error.H"

#include <cstdlib>
#include <string>

namespace Foam
{

[[noreturn]] inline void couplingFatal(const std::string& msg)
{
    FatalErrorInFunction << msg.c_str() << exit(FatalError);
    std::abort();
}

} // End namespace Foam

#endif

// ************************************************************************* //
