/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- reading constant/couplingProperties, starting
    LIGGGHTS, choosing the interval and the mapping
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "caseChecks.H"
#include "couplingFatal.H"
#include "foamMeshView.H"
#include "soilcfd/errors.hpp"
#include "soilcfd/subcycle.hpp"


#include <fstream>
#include <sstream>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::checkSettings()
{
    const std::string where("constant/couplingProperties");
    try
    {
        caseChecks::checkNoDuplicates(dict_.objectPath(), where);
        settings_ = caseChecks::readSettings
        (
            dict_, soilcfd::couplingPropertiesSettings(), where
        );
        // The DEM state is written and read through LIGGGHTS commands: even quoted, it
        // reads $ as a variable, * as the timestep and % as the processor in a name.
        const std::string folder(restart_.restartFolder());
        const std::string::size_type bad = folder.find_first_of("$\"*%");
        if (bad != std::string::npos)
        {
            throw soilcfd::ConfigError
            (
                "the case's folder '" + folder + "' holds '" + folder[bad] + "', which LIGGGHTS"
                " would read as part of a command in write_restart and read_restart ($ a"
                " variable, * the timestep, % the processor, \" a quote); move the case to a"
                " path without $, \", * and %"
            );
        }
    }
    catch (const soilcfd::ConfigError& e)
    {
        couplingFatal(e.what());
    }
}


// The text of the LIGGGHTS script and of the files it includes (paths as LIGGGHTS reads
// them: relative to the CFD case, where it runs), for the checks below.
std::string Foam::demCoupling::scriptText(const std::string& script)
{
    std::vector<std::string> files{script};
    std::string text;
    for (std::size_t k = 0; k < files.size() && k < 20; ++k)
    {
        std::ifstream in(files[k]);
        std::string line;
        while (std::getline(in, line))
        {
            text += line + '\n';
            std::istringstream words(line);
            std::string command, name;
            if (words >> command >> name && command == "include") files.push_back(name);
        }
    }
    return text;
}


// A script that does not read the restart file would create its grains anew and, before
// soilFoam could see that after it ran, truncate the files it writes (a trajectory of the
// run being resumed): it must name `restart_file`.
void Foam::demCoupling::requireResumingScript
(
    const std::string& script,
    const std::string& text
) const
{
    if (text.find("restart_file") != std::string::npos) return;
    throw soilcfd::ConfigError
    (
        script + ": this run resumes at t = " + mesh_.time().timeName() + " from "
      + "demRestart/" + mesh_.time().timeName() + ".restart, but the script (and what it"
        " includes) never names ${restart_file}: it would create its grains anew and"
        " overwrite its output files. Read the DEM state when soilFoam sets restarted == 1,"
        " e.g. `if \"${restarted} == 1\" then \"read_restart ${restart_file}\"` (docs/user/restart.md)"
    );
}


// A demVariables name the script never uses is most likely a typo, and LIGGGHTS would
// silently keep the script's own value: said at the start.
void Foam::demCoupling::warnUnusedVariables
(
    const std::string& script,
    const std::string& text,
    const soilcfd::DemLaunch& options
) const
{
    for (const auto& v : options.variables)
    {
        const std::string& name = v.first;
        const bool used =
            text.find("${" + name + "}") != std::string::npos
         || text.find("v_" + name) != std::string::npos
         || (name.size() == 1 && text.find("$" + name) != std::string::npos);
        if (!used)
        {
            Info<< nl << "Warning: constant/couplingProperties: demVariables: '"
                << name.c_str() << "' is not used by " << script.c_str()
                << " (nor by the files it includes): a typo? LIGGGHTS keeps the script's"
                   " own value then" << nl << endl;
        }
    }
}


std::string Foam::demCoupling::scriptPath() const
{
    // A Foam::string, not a fileName: a file name with a space would be cut
    Foam::string script(settings_.text("demScript"));
    return script.expand();
}


soilcfd::DemLaunch Foam::demCoupling::liggghtsOptions
(
    const fileName& restart,
    const bool resumed
) const
{
    soilcfd::DemLaunch options;
    options.script = scriptPath();
    options.logFile = settings_.text("demLog");
    options.quietRuns = settings_.flag("quietDem");
    options.allowPreRun = settings_.flag("demPreRun");
    if (dict_.found("demVariables"))
    {
        const dictionary& vars = dict_.subDict("demVariables");
        for (const entry& e : vars)
        {
            // All 17 digits: the script gets the very number the dictionary holds (a
            // lattice spacing rounded to fewer digits can turn grains that only touch
            // into grains that overlap)
            OStringStream os;
            os.precision(17);
            const ITstream& is = e.stream();
            forAll(is, i)
            {
                if (i) os << ' ';
                // Strings go to LIGGGHTS without OpenFOAM's quotes
                if (is[i].isString()) os << is[i].stringToken().c_str();
                else os << is[i];
            }
            options.variables.push_back({e.keyword(), os.str()});
        }
    }
    const std::string text = scriptText(options.script);
    if (resumed)
    {
        requireResumingScript(options.script, text);
    }
    warnUnusedVariables(options.script, text, options);
    // The engine passes these on as the script's variables restarted and restart_file
    options.resumed = resumed;
    options.restartFile = restart;
    if (resumed)
    {
        options.logFile += "." + mesh_.time().timeName();
    }
    return options;
}


void Foam::demCoupling::resume(const fileName& restart)
{
    restart_.checkResumed(*dem_, restart, scriptPath());
    Info<< "Coupling: resumed at t = " << mesh_.time().timeName()
        << " from " << restart << nl;
}


void Foam::demCoupling::setUpInterval(const bool resumed)
{
    const soilcfd::SubCycleSchedule schedule
    (
        dem_->timestep(), dem_->stepsPerCoupling()
    );
    if (mesh_.time().controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
    {
        throw soilcfd::ConfigError
        (
            "system/controlDict: adjustTimeStep must be off: the CFD step is fixed to "
            "'every' DEM steps"
        );
    }
    soilcfd::AdaptiveCoupling::Constants c;
    c.dtDem = dem_->timestep();
    c.cellSize = minCellSize_;
    c.implicitDrag = dem_->implicitDrag();
    if (dict_.found("adaptiveCoupling"))
    {
        std::vector<double> events;
        const soilcfd::AdaptiveSettings adaptive = readAdaptive(events);
        interval_.reset(new soilcfd::AdaptiveCoupling(c, adaptive, events));
        // The first step: deltaT of controlDict (or of the restart time), which
        // must be a whole number of DEM steps.
        interval_->startFrom(mesh_.time().deltaTValue(), "system/controlDict: deltaT");
    }
    else
    {
        schedule.checkCfdTimeStep
        (
            mesh_.time().deltaTValue(),
            "system/controlDict: deltaT",
            "'" + dem_->fixCommand() + "' with the DEM timestep"
        );
        interval_.reset(new soilcfd::AdaptiveCoupling(c, dem_->stepsPerCoupling()));
    }
    if (resumed)
    {
        // An adaptive run goes on with the interval chosen at the restart time
        // (setFirstTimeStep() hands it to the Time)
        // (its manifest has vouched for the file)
        const word name = restart_.restartName();
        interval_->restore
        (
            restart_.couplingState(name),
            "demRestart/" + name + ".coupling"
        );
    }
}


void Foam::demCoupling::setUpMapping()
{
    const soilcfd::PolyMesh view = meshView(mesh_);
    locator_ = soilcfd::makeLocator
    (
        view,
        settings_.text("locate"),
        "constant/couplingProperties: locate",
        MPI_COMM_WORLD
    );
    voidFraction_ = soilcfd::VoidFractionRegistry::instance().create
    (
        settings_.text("voidFraction"),
        "constant/couplingProperties: voidFraction",
        settings_
    );
    if (voidFraction_->needsLattice() && !locator_->lattice())
    {
        throw soilcfd::ConfigError
        (
            "constant/couplingProperties: voidFraction '"
          + settings_.text("voidFraction")
          + "' needs a mesh that is a uniform box lattice of cells (blockMesh, one block)"
            " and, in parallel, pieces that are boxes of whole cells (decomposePar method"
            " simple with n dividing the cell counts); this mesh or decomposition is not one,"
            " or locate is 'general'. Use centre or divided"
        );
    }
    map_.reset(new soilcfd::CouplingMap(*locator_, *voidFraction_, MPI_COMM_WORLD));
    exchange_.reset
    (
        new couplingExchange
        (
            mesh_, *dem_, *map_, timers_, rho_,
            settings_.real("minPorosity"), settings_.flag("ddtPorosity"),
            settings_.text("interpolation")
        )
    );
    startFineCellWatch();
}


void Foam::demCoupling::printSetup() const
{
    const label steps = interval_->nextSteps();
    Info<< "Coupling: " << dem_->fixCommand().c_str() << nl
        << "    model " << soilcfd::toString(dem_->formulation())
        << ", dt_DEM " << dem_->timestep()
        << " s x " << steps << " steps = deltaT "
        << steps*dem_->timestep() << " s";
    if (interval_->adaptive())
    {
        Info<< ", adaptive within " << interval_->settings().minSteps << " to "
            << interval_->settings().maxSteps << " steps";
    }
    Info<< nl
        << "    void fraction "
        << settings_.text("voidFraction").c_str()
        << ", locate " << locator_->name()
        << ", interpolation " << settings_.text("interpolation").c_str()
        << ", dn/dt " << (settings_.flag("ddtPorosity") ? "on" : "off")
        << ", particles " << label(dem_->globalCount()) << nl << endl;
}


soilcfd::AdaptiveSettings Foam::demCoupling::readAdaptive
(
    std::vector<double>& events
) const
{
    const std::string where("constant/couplingProperties: adaptiveCoupling");
    const dictionary& d = dict_.subDict("adaptiveCoupling");
    const soilcfd::AdaptiveSettings a
    (
        caseChecks::readSettings(d, soilcfd::adaptiveCouplingSettings(), where)
    );
    for (const scalar te : d.lookupOrDefault<scalarList>("events", scalarList()))
    {
        soilcfd::requireNumber(where, "events", te, soilcfd::Range::atLeast(0), "times, s");
        events.push_back(te);
    }
    a.validate(where);
    return a;
}


// ************************************************************************* //
