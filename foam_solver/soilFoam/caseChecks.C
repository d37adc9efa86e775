/*---------------------------------------------------------------------------*\
    soilFoam: Foam::caseChecks -- the numbers of the case's dictionaries
\*---------------------------------------------------------------------------*/

#include "caseChecks.H"
#include "IFstream.H"
#include "ITstream.H"
#include "error.H"

#include "soilcfd/errors.hpp"

#include <regex>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// An entry as the user wrote it, for a message
std::string written(const Foam::ITstream& is)
{
    Foam::OStringStream os;
    forAll(is, i)
    {
        if (i) os << ' ';
        os << is[i];
    }
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::caseChecks::readNumber
(
    const dictionary& dict,
    const word& key,
    const std::string& where,
    const scalar fallback
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (!e)
    {
        return fallback;
    }
    if (e->isDict())
    {
        throw soilcfd::ConfigError(where + ": " + key + " must be a number, not a dictionary");
    }
    // The value is the last token: `nu 1e-6;`, `nu [0 2 -1 0 0 0 0] 1e-6;`
    const ITstream& is = e->stream();
    const label n = is.size();
    if (n > 0)
    {
        const token& last = is[n - 1];
        if (last.isNumber())
        {
            const bool negated =
                n > 1 && is[n - 2].isPunctuation()
             && is[n - 2].pToken() == token::SUBTRACT;
            return negated ? -last.number() : last.number();
        }
        double x = 0;
        if (last.isWord() && soilcfd::parseNonFiniteWord(last.wordToken(), x))
        {
            const bool negated =
                n > 1 && is[n - 2].isPunctuation()
             && is[n - 2].pToken() == token::SUBTRACT;
            return negated ? -x : x;
        }
    }
    throw soilcfd::ConfigError
    (
        where + ": " + key + " = '" + written(is) + "' is not a number"
    );
}


Foam::scalar Foam::caseChecks::readNumber
(
    const dictionary& dict,
    const word& key,
    const std::string& where
)
{
    if (!dict.findEntry(key, keyType::LITERAL))
    {
        throw soilcfd::ConfigError(where + ": keyword " + key + " is missing; it is required");
    }
    return readNumber(dict, key, where, 0);
}


Foam::scalar Foam::caseChecks::checkedNumber
(
    const dictionary& dict,
    const word& key,
    const std::string& where,
    const scalar fallback,
    const soilcfd::Range& range,
    const std::string& meaning
)
{
    const scalar x = readNumber(dict, key, where, fallback);
    soilcfd::requireNumber(where, key, x, range, meaning);
    return x;
}


soilcfd::Settings Foam::caseChecks::readSettings
(
    const dictionary& dict,
    const soilcfd::SettingTable& table,
    const std::string& where
)
{
    std::vector<std::pair<std::string, std::string>> given;
    for (const entry& e : dict)
    {
        const std::string key(e.keyword());
        const soilcfd::Setting* s = table.find(key);
        std::string value;
        if (e.isDict())
        {
            value = "{ }";
        }
        else if
        (
            s && (s->kind == soilcfd::SettingKind::Integer || s->kind == soilcfd::SettingKind::Real)
        )
        {
            value = soilcfd::formatNumber(readNumber(dict, e.keyword(), where));
        }
        else
        {
            const ITstream& is = e.stream();
            if (is.size() == 1 && is[0].isWord()) value = is[0].wordToken();
            else if (is.size() == 1 && is[0].isString()) value = is[0].stringToken();
            else value = written(is);
        }
        given.emplace_back(key, value);
    }
    return table.parse(given, where);
}


void Foam::caseChecks::checkNoDuplicates
(
    const fileName& file,
    const std::string& where
)
{
    {
        // A keyword set again after an #include, or after a dictionary copied in with
        // `$name;` (`top { $bottom; name top; }`), is OpenFOAM's way to override it
        IFstream text(file);
        std::string line;
        const std::regex copied("(^|[{;[:space:]])\\$[A-Za-z_][A-Za-z0-9_.:/]*[[:space:]]*;");
        while (text.good())
        {
            text.getLine(line);
            if (line.find("#include") != std::string::npos) return;
            if (std::regex_search(line, copied)) return;
        }
    }
    IFstream is(file);
    if (!is.good())
    {
        return;  // the reader of the file says what is missing
    }
    // OpenFOAM keeps the last of two equal keywords; read once more with duplicates as
    // errors. Any other fault of the file is left to the reader that follows.
    const bool throwing = FatalIOError.throwExceptions(true);
    entry::globalInputMode = entry::inputMode::ERROR;
    std::string message;
    try
    {
        dictionary probe;
        probe.read(is);
    }
    catch (const IOerror& e)
    {
        const std::string text(e.message());
        const std::string tag("duplicate entry: ");
        const std::string::size_type at = text.find(tag);
        if (at != std::string::npos)
        {
            std::string key = text.substr(at + tag.size());
            key = key.substr(0, key.find_first_of(" \n"));
            message = where + ": keyword '" + key + "' is given twice (the second time at line "
                + std::to_string(e.ioStartLineNumber()) + "); OpenFOAM would use the last one"
                " silently. Keep one";
        }
    }
    catch (const error&)
    {}
    entry::resetInputMode();
    FatalIOError.throwExceptions(throwing);
    if (!message.empty())
    {
        throw soilcfd::ConfigError(message);
    }
}


void Foam::caseChecks::checkControlDict(const fileName& caseDir)
{
    const std::string where("system/controlDict");
    const fileName file(caseDir/"system"/"controlDict");
    IFstream is(file);
    if (!is.good())
    {
        return;  // Time says it is missing
    }
    checkNoDuplicates(file, where);
    const dictionary d(is);
    using soilcfd::Range;
    soilcfd::requireNumber
    (
        where, "deltaT", readNumber(d, "deltaT", where), Range::above(0),
        "the CFD time step, s: `every` x the DEM timestep"
    );
    checkedNumber(d, "startTime", where, 0, Range::any(), "s");
    checkedNumber(d, "endTime", where, 0, Range::any(), "s");

    const wordList controls
    ({
        "timeStep", "runTime", "adjustableRunTime", "adjustable", "clockTime", "cpuTime"
    });
    const word control = d.lookupOrDefault<word>("writeControl", "timeStep");
    if (!controls.found(control))
    {
        throw soilcfd::ConfigError
        (
            where + ": writeControl '" + control + "' is not allowed; allowed: timeStep"
            " (writeInterval in CFD steps), runTime, adjustableRunTime (in s), clockTime,"
            " cpuTime (in s of wall or CPU time)"
        );
    }
    const scalar interval = readNumber(d, "writeInterval", where);
    if (control == "timeStep")
    {
        soilcfd::requireInteger
        (
            where, "writeInterval", interval, Range::atLeast(1),
            "CFD steps between writes, with writeControl timeStep"
        );
    }
    else
    {
        soilcfd::requireNumber
        (
            where, "writeInterval", interval, Range::above(0),
            "s between writes, with writeControl " + control
        );
    }
    soilcfd::requireInteger
    (
        where, "purgeWrite", readNumber(d, "purgeWrite", where, 0), Range::atLeast(0),
        "time directories kept; 0 keeps all"
    );
    soilcfd::requireInteger
    (
        where, "writePrecision", readNumber(d, "writePrecision", where, 6), Range::atLeast(1),
        "digits"
    );
    soilcfd::requireInteger
    (
        where, "timePrecision", readNumber(d, "timePrecision", where, 6), Range::atLeast(1),
        "digits"
    );
}


void Foam::caseChecks::checkTransportProperties(const dictionary& dict)
{
    readSettings(dict, soilcfd::transportPropertiesSettings(), "constant/transportProperties");
}


Foam::dimensionedScalar Foam::caseChecks::readProperty
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const std::string& unit
)
{
    const bool throwing = FatalIOError.throwExceptions(true);
    try
    {
        dimensionedScalar value(key, dims, dict);
        FatalIOError.throwExceptions(throwing);
        return value;
    }
    catch (const Foam::error&)
    {
        FatalIOError.throwExceptions(throwing);
    }
    OStringStream expected;
    expected << dims;
    couplingFatal
    (
        "constant/transportProperties: " + key + " = '" + written(dict.lookup(key))
      + "': its dimensions must be " + expected.str() + " (" + unit + "), or none (a bare"
        " number is read in " + unit + ")"
    );
}


// ************************************************************************* //
