/*---------------------------------------------------------------------------*\
Namespace
    Foam::caseChecks

Description
    The numbers of the case's dictionaries, checked before anything uses them
    (OpenFOAM itself would divide by a writeInterval of 0, the drag by a
    viscosity of 0): NaN, infinity and out-of-range values, and a keyword
    given twice, each stop the run with one message naming the file, the
    keyword, the value and what is allowed (the ranges and the message text:
    adapter/include/soilcfd/checks.hpp).

SourceFiles
    caseChecks.C

\*---------------------------------------------------------------------------*/

#ifndef caseChecks_H
#define caseChecks_H

#include "dictionary.H"
#include "fileName.H"

#include <string>

#include "soilcfd/checks.hpp"
#include "soilcfd/settings.hpp"

namespace Foam
{
namespace caseChecks
{

//- The number of entry `key` ("nan" and "inf" read as such, so that the check
//  names them); `fallback` if absent. Throws soilcfd::ConfigError if the entry
//  is not a number.
scalar readNumber
(
    const dictionary& dict,
    const word& key,
    const std::string& where,
    const scalar fallback
);

//- As readNumber, and the entry must be there
scalar readNumber(const dictionary& dict, const word& key, const std::string& where);

//- readNumber, then the range (soilcfd::requireNumber)
scalar checkedNumber
(
    const dictionary& dict,
    const word& key,
    const std::string& where,
    const scalar fallback,
    const soilcfd::Range& range,
    const std::string& meaning
);

//- The entries of `dict` read against their declaration (soilcfd/settings.hpp):
//  unknown keywords, kinds, ranges (NaN and infinity named as such), required
//  ones. Throws soilcfd::ConfigError naming `where`.
soilcfd::Settings readSettings
(
    const dictionary& dict,
    const soilcfd::SettingTable& table,
    const std::string& where
);

//- A keyword given twice in `file`, at any level: throws ConfigError naming it
void checkNoDuplicates(const fileName& file, const std::string& where);

//- system/controlDict of the case in `caseDir`, before Time reads it
void checkControlDict(const fileName& caseDir);

//- constant/transportProperties: nu and rho finite and > 0
void checkTransportProperties(const dictionary& dict);

} // End namespace caseChecks
} // End namespace Foam

#endif

// ************************************************************************* //
