/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- reading constant/couplingProperties, starting
    LIGGGHTS, choosing the interval and the mapping
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "caseChecks.H"
#include "couplingFatal.H"
#include "foamMeshView.H"
#include "liggghts_session.h"
#include "soilcfd/errors.hpp"
#include "soilcfd/subcycle.hpp"

#include "IFstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::wordList allowedKeywords
({
    "demScript", "voidFraction", "locate", "minPorosity", "ddtPorosity",
    "quietDem", "demLog", "demVariables", "adaptiveCoupling", "demPreRun"
});

const Foam::wordList adaptiveKeywords
({
    "minSteps", "maxSteps", "particleCourant", "fluidCourant", "forceChange",
    "porosityChange", "pressureChange", "maxTauRatio", "growth", "events"
});

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const std::string& where
)
{
    for (const word& key : dict.toc())
    {
        if (!allowed.found(key))
        {
            std::string list;
            for (const word& k : allowed) list += (list.empty() ? "" : ", ") + k;
            couplingFatal(where + ": unknown keyword '" + key + "'; allowed: " + list);
        }
    }
}


void Foam::demCoupling::checkSettings()
{
    const std::string where("constant/couplingProperties");
    try
    {
        caseChecks::checkNoDuplicates(dict_.objectPath(), where);
        checkKeywords(dict_, allowedKeywords, where);
        minPorosity_ = caseChecks::checkedNumber
        (
            dict_, "minPorosity", where, 0.1, soilcfd::Range::open(0, 1),
            "floor of the porosity in the fluid equations and the drag"
        );
    }
    catch (const soilcfd::ConfigError& e)
    {
        couplingFatal(e.what());
    }
}


soilcfd::LiggghtsOptions Foam::demCoupling::liggghtsOptions
(
    const fileName& restart,
    const bool resumed
) const
{
    soilcfd::LiggghtsOptions options;
    options.script = fileName(dict_.get<fileName>("demScript")).expand();
    options.logFile = dict_.lookupOrDefault<fileName>("demLog", "log.liggghts");
    options.quietRuns = dict_.lookupOrDefault<Switch>("quietDem", true);
    options.allowPreRun = dict_.lookupOrDefault<Switch>("demPreRun", false);
    if (dict_.found("demVariables"))
    {
        const dictionary& vars = dict_.subDict("demVariables");
        for (const entry& e : vars)
        {
            // All 17 digits: a lattice spacing of 0.49999961 mm is not 0.5 mm (grains
            // that overlap by 0.4 nm against grains that only touch)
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
    options.variables.push_back({"restarted", resumed ? "1" : "0"});
    options.variables.push_back({"restart_file", resumed ? restart : "none"});
    if (resumed)
    {
        options.logFile += "." + mesh_.time().timeName();
    }
    return options;
}


void Foam::demCoupling::resume(const fileName& restart)
{
    checkResumed(restart);
    // What the adaptive interval remembers beyond the fields (writeRestart); the
    // manifest has vouched for the file, so every entry is there
    IFstream is(restart.lessExt() + ".coupling");
    const dictionary d(is);
    pressurePeak_ = d.get<scalar>("pressurePeak");
    const scalarList f(d.get<scalarList>("pressureFloor"));
    if (f.size() != 3)
    {
        FatalIOErrorInFunction(d)
            << "pressureFloor: 3 numbers expected" << exit(FatalIOError);
    }
    pressureFloor_.restore({f[0], f[1], f[2]});
    resumedSteps_ = d.get<label>("nextSteps");
    Info<< "Coupling: resumed at t = " << mesh_.time().timeName()
        << " from " << restart << nl;
}


soilcfd::AdaptiveSettings Foam::demCoupling::setUpInterval()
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
    soilcfd::AdaptiveSettings adaptive;
    if (dict_.found("adaptiveCoupling"))
    {
        adaptive = readAdaptive();
        events_ = dict_.subDict("adaptiveCoupling").lookupOrDefault<scalarList>
        (
            "events", scalarList()
        );
        Foam::sort(events_);
        controller_.reset(new soilcfd::IntervalController(adaptive, dem_->timestep()));
        // The first step: deltaT of controlDict (or of the restart time), which
        // must be a whole number of DEM steps within the bounds.
        const scalar ratio = mesh_.time().deltaTValue()/dem_->timestep();
        nextSteps_ = label(std::floor(ratio + 0.5));
        if (mag(ratio - nextSteps_) > 1e-6*ratio || nextSteps_ < 1)
        {
            throw soilcfd::ConfigError
            (
                "system/controlDict: deltaT = " + std::to_string(mesh_.time().deltaTValue())
              + " s is not a whole number of DEM timesteps ("
              + std::to_string(dem_->timestep()) + " s)"
            );
        }
    }
    else
    {
        schedule.checkCfdTimeStep
        (
            mesh_.time().deltaTValue(),
            "system/controlDict: deltaT",
            "'" + dem_->fixCommand() + "' with the DEM timestep"
        );
        nextSteps_ = dem_->stepsPerCoupling();
    }
    if (controller_ && resumedSteps_ > 0)
    {
        // The interval chosen at the restart time (soilFoam starts from controlDict's
        // deltaT otherwise): setFirstTimeStep() hands it to the Time
        nextSteps_ = resumedSteps_;
    }
    lastSteps_ = nextSteps_;
    guards_.reset
    (
        new soilcfd::StabilityGuards
        (
            soilcfd::GuardLimits(), dem_->timestep(), dem_->implicitDrag(),
            bool(controller_), adaptive.minSteps
        )
    );
    return adaptive;
}


void Foam::demCoupling::setUpMapping()
{
    const soilcfd::PolyMesh view = meshView(mesh_);
    locator_ = soilcfd::makeLocator
    (
        view,
        dict_.lookupOrDefault<word>("locate", "auto"),
        "constant/couplingProperties: locate",
        MPI_COMM_WORLD
    );
    voidFraction_ = soilcfd::VoidFractionRegistry::instance().create
    (
        dict_.lookupOrDefault<word>("voidFraction", "centre"),
        "constant/couplingProperties: voidFraction"
    );
    if (voidFraction_->needsLattice() && !locator_->lattice())
    {
        throw soilcfd::ConfigError
        (
            "constant/couplingProperties: voidFraction '"
          + dict_.lookupOrDefault<word>("voidFraction", "centre")
          + "' needs a mesh that is a uniform box lattice of cells (blockMesh, one block)"
            " and, in parallel, pieces that are boxes of whole cells (decomposePar method"
            " simple with n dividing the cell counts); this mesh or decomposition is not one,"
            " or locate is 'general'. Use centre or divided"
        );
    }
    map_.reset(new soilcfd::CouplingMap(*locator_, *voidFraction_, MPI_COMM_WORLD));
}


void Foam::demCoupling::printSetup(const soilcfd::AdaptiveSettings& adaptive) const
{
    Info<< "Coupling: " << dem_->fixCommand().c_str() << nl
        << "    model " << soilcfd::toString(dem_->formulation())
        << ", dt_DEM " << dem_->timestep()
        << " s x " << nextSteps_ << " steps = deltaT "
        << nextSteps_*dem_->timestep() << " s";
    if (controller_)
    {
        Info<< ", adaptive within " << adaptive.minSteps << " to "
            << adaptive.maxSteps << " steps";
    }
    Info<< nl
        << "    void fraction "
        << dict_.lookupOrDefault<word>("voidFraction", "centre")
        << ", locate " << locator_->name()
        << ", dn/dt " << (ddtPorosity_ ? "on" : "off")
        << ", particles " << label(dem_->globalCount()) << nl << endl;
}


soilcfd::AdaptiveSettings Foam::demCoupling::readAdaptive() const
{
    const word where("constant/couplingProperties: adaptiveCoupling");
    const dictionary& d = dict_.subDict("adaptiveCoupling");
    checkKeywords(d, adaptiveKeywords, where);
    soilcfd::AdaptiveSettings a;
    using caseChecks::readNumber;
    const scalar minSteps = readNumber(d, "minSteps", where, a.minSteps);
    const scalar maxSteps = readNumber(d, "maxSteps", where, a.maxSteps);
    soilcfd::requireInteger
    (
        where, "minSteps", minSteps, soilcfd::Range::atLeast(1), "DEM steps per CFD step"
    );
    soilcfd::requireInteger
    (
        where, "maxSteps", maxSteps, soilcfd::Range::atLeast(1), "DEM steps per CFD step"
    );
    a.minSteps = label(minSteps);
    a.maxSteps = label(maxSteps);
    a.particleCourant = readNumber(d, "particleCourant", where, a.particleCourant);
    a.fluidCourant = readNumber(d, "fluidCourant", where, a.fluidCourant);
    a.forceChange = readNumber(d, "forceChange", where, a.forceChange);
    a.porosityChange = readNumber(d, "porosityChange", where, a.porosityChange);
    a.pressureChange = readNumber(d, "pressureChange", where, a.pressureChange);
    a.maxTauRatio = readNumber(d, "maxTauRatio", where, a.maxTauRatio);
    a.growth = readNumber(d, "growth", where, a.growth);
    for (const scalar te : d.lookupOrDefault<scalarList>("events", scalarList()))
    {
        soilcfd::requireNumber(where, "events", te, soilcfd::Range::atLeast(0), "times, s");
    }
    a.validate(where);
    return a;
}


// ************************************************************************* //
