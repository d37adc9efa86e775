/*---------------------------------------------------------------------------*\
Class
    Foam::demCoupling

Description
    The CFD side of the coupling: starts LIGGGHTS in-process on the script
    named in constant/couplingProperties, runs its sub-cycles, and moves data
    between particles and cells through the host-free adapter (soilcfd::).

    constant/couplingProperties (docs/user/soilFoam.md):
        demScript     "../DEM/in.case";  // LIGGGHTS input, relative to the case
        voidFraction  centre;            // centre | divided | trilinear | overlap | hat
        locate        auto;              // auto | structured | general
        minPorosity   0.1;               // floor of n in the fluid equations
        ddtPorosity   on;                // dn/dt in continuity
        quietDem      on;                // DEM screen output of runs to log only
        demLog        "log.liggghts";
        demVariables  { name value; }    // passed to LIGGGHTS as -var name value
        adaptiveCoupling { minSteps 10; maxSteps 1000; ... }  // optional: the
                                         // interval from the measured rates (docs/user/adaptive-coupling.md)
        demPreRun     off;               // on: the script may run the DEM before
                                         // the coupling (a stage preparing the grains)

    Every number is checked for NaN, infinity and range, and a keyword given
    twice is an error (caseChecks.H).

    Restart: at every write time the DEM state goes to demRestart/ in the case
    next to the fields (demRestartPoints). A run started from a later time
    (startFrom latestTime) checks that restart point, then passes
    -var restarted 1 -var restart_file <that file> to the script, which reads it
    instead of creating the particles (docs/user/restart.md).

    The parts: the interval and the guards (soilcfd::AdaptiveCoupling), the
    fields <-> particles (couplingExchange), the restart points
    (demRestartPoints), the coupling log and the end-of-run report
    (couplingReport); this class starts them and calls them in the order of
    the algorithm (soilFoam.C).

SourceFiles
    demCoupling.C         constructor, the steps of the algorithm
    demCouplingSetup.C    couplingProperties, starting LIGGGHTS, interval, mapping
    demCouplingChecks.C   what the grains and the mesh must agree on at the start

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_H
#define demCoupling_H

#include "fvCFD.H"

#include <memory>
#include <string>
#include <vector>

#include "couplingExchange.H"
#include "couplingReport.H"
#include "demRestartPoints.H"

#include "soilcfd/adaptive_coupling.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/dem_engine.hpp"
#include "soilcfd/locate.hpp"
#include "soilcfd/timers.hpp"
#include "soilcfd/void_fraction.hpp"

namespace Foam
{

class demCoupling
{
    // Private data

        const fvMesh& mesh_;
        IOdictionary dict_;
        const scalar rho_;
        const scalar mu_;
        //- couplingProperties as read and checked (checkSettings)
        soilcfd::Settings settings_;

        //- The grains outside the mesh were reported (at the first sampleFluid)
        bool checkedCover_ = false;

        //- Grains in too fine cells are counted at each mapping until warned of
        //  (startFineCellWatch, watchFineCells)
        bool watchingFineCells_ = false;

        soilcfd::Timers timers_;
        demRestartPoints restart_;
        std::unique_ptr<soilcfd::DemEngine> dem_;
        std::unique_ptr<soilcfd::CellLocator> locator_;
        std::unique_ptr<soilcfd::VoidFractionModel> voidFraction_;
        std::unique_ptr<soilcfd::CouplingMap> map_;
        std::unique_ptr<couplingExchange> exchange_;
        std::unique_ptr<couplingReport> report_;

        //- The interval, fixed ('every') or adaptive, and the guards
        std::unique_ptr<soilcfd::AdaptiveCoupling> interval_;

        const scalar minCellSize_;        // cube root of the smallest cell's volume [m]
        const soilcfd::Box meshBox_;      // whole mesh


    // Private Member Functions

        //- couplingProperties read against its declaration (settings_case.cpp):
        //  no unknown keyword, none twice, every value of its kind and range
        //  (fatal if wrong)
        void checkSettings();

        //- A resumed run's script must read the restart file: refused before
        //  LIGGGHTS runs it (it would overwrite its output files) otherwise
        void requireResumingScript
        (
            const std::string& script,
            const std::string& text
        ) const;

        //- The script and the files it includes, as text
        static std::string scriptText(const std::string& script);

        //- A demVariables name the script never uses: warned (a typo?)
        void warnUnusedVariables
        (
            const std::string& script,
            const std::string& text,
            const soilcfd::DemLaunch& options
        ) const;

        //- A mesh 100 times larger or smaller than the DEM box: warned
        void reportScaleMismatch() const;

        //- The mapping counts the grains in cells of less than two diameters
        //  (the porosity cannot average them), unless the mesh is a 1D column
        void startFineCellWatch();

        //- Warned once, at the first mapping that finds such a grain in the
        //  fluid (grains may rain in later), with their count and the finest
        void watchFineCells();

        //- Every cell spans the whole mesh in two directions (over all ranks)
        bool oneCellAcross() const;

        //- Grains that no cell holds at the start: a warning with their count, the
        //  first one and the mesh's bounds (grains in air above the water are normal)
        void reportGrainsOutside(const soilcfd::LocalParticles& local) const;

        //- The script, its log and demVariables (all digits), and the restart
        //  variables the script reads (restarted, restart_file)
        soilcfd::DemLaunch liggghtsOptions
        (
            const fileName& restart,
            const bool resumed
        ) const;

        //- A restarted run: check the DEM read the state of this time
        void resume(const fileName& restart);

        //- Fixed ('every') or adaptive interval, checked against controlDict;
        //  on a restarted run, the state it had at the restart time
        void setUpInterval(const bool resumed);

        //- Locator, void fraction model and the particle-cell map
        void setUpMapping();

        //- What the coupling runs with, in the log
        void printSetup() const;

        //- adaptiveCoupling settings from the dictionary (checked), and its
        //  events into `events`
        soilcfd::AdaptiveSettings readAdaptive(std::vector<double>& events) const;

        //- demScript as LIGGGHTS opens it (environment variables expanded)
        std::string scriptPath() const;


public:

    //- Construct from mesh and fluid properties; starts LIGGGHTS
    demCoupling
    (
        const fvMesh& mesh,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    );

    ~demCoupling();


    // Member Functions

        //- Porosity of the initial packing (then sampleFluid: the fluid state
        //  it sees first)
        void initialise(volScalarField& n, const volScalarField& p);

        //- Adaptive coupling: the first CFD step is the interval the controller had
        //  chosen (on a restart, the one chosen at the restart time)
        void setFirstTimeStep(Time& runTime) const;

        //- At a fixed CFD step: says so when endTime, or a writeInterval in
        //  seconds, falls between two steps
        void warnTimesBetweenSteps(const Time& runTime) const;

        //- One DEM sub-cycle, then particles -> cells
        void evolve(volScalarField& n, volVectorField& F, volScalarField& K);

        //- Cells -> particles: fluid state frozen for the next sub-cycle. The
        //  velocity is the one the face fluxes carry, reconstruct(phi)/n: where
        //  the porosity jumps (a bed's surface, its layers) the cell-centre U of
        //  the momentum equation differs from it by up to tens of percent, and
        //  the grains there would get a drag that no flux supports.
        void sampleFluid
        (
            const surfaceScalarField& phi,
            const volScalarField& n,
            const volScalarField& p
        );

        //- After the fluid step: measure the rates, run the guards, log the step,
        //  and (adaptive) set the next CFD time step to the chosen DEM steps x dt
        void control
        (
            Time& runTime,
            const volVectorField& U,
            const volScalarField& n,
            const volScalarField& p
        );

        //- dn/dt for continuity (zero if ddtPorosity is off)
        tmp<volScalarField> ddtPorosity(const volScalarField& n) const
        {
            return exchange_->ddtPorosity(n);
        }

        soilcfd::Formulation formulation() const
        {
            return dem_->formulation();
        }

        soilcfd::Timers& timers()
        {
            return timers_;
        }

        label particlesInFluid() const
        {
            return exchange_->particlesInFluid();
        }

        //- DEM state next to the fields just written (restart point)
        void writeRestart();

        //- Timing breakdown and summary at the end of the run
        void finish(const scalar wallSeconds) const;

        //- Destroy the LIGGGHTS instance (before MPI_Finalize)
        void shutdown();
};

} // End namespace Foam

#endif
