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
#include "dimensionedScalar.H"
#include "fileName.H"
#include "volFields.H"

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

//- Entry `key` of constant/transportProperties as a dimensionedScalar of
//  `dims`: dimensions written in the file that differ stop the run with one
//  message (OpenFOAM's own aborts with a stack trace)
dimensionedScalar readProperty
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const std::string& unit
);

//- The dimensions 0/<field> declares must be `dims` (`meaning`: its unit and
//  what it is), or the run stops naming the file
template<class FieldType>
void checkFieldDimensions
(
    const FieldType& field,
    const dimensionSet& dims,
    const std::string& meaning
);

} // End namespace caseChecks
} // End namespace Foam

#include "couplingFatal.H"
#include "OStringStream.H"

template<class FieldType>
void Foam::caseChecks::checkFieldDimensions
(
    const FieldType& field,
    const dimensionSet& dims,
    const std::string& meaning
)
{
    if (field.dimensions() == dims)
    {
        return;
    }
    OStringStream given, expected;
    given << field.dimensions();
    expected << dims;
    couplingFatal
    (
        field.time().timeName() + "/" + field.name() + ": dimensions " + given.str()
      + " are not allowed; they must be " + expected.str() + " (" + meaning
      + "; docs/user/boundary-conditions.md)"
    );
}

#endif

// ************************************************************************* //
