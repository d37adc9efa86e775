/*---------------------------------------------------------------------------*\
Class
    Foam::demCoupling

Description
    The CFD side of the coupling: starts LIGGGHTS in-process on the script
    named in constant/couplingProperties, runs its sub-cycles, and moves data
    between particles and cells through the host-free adapter (soilcfd::).

    constant/couplingProperties (README.md, "Solver dictionaries"):
        demScript     "../DEM/in.case";  // LIGGGHTS input, relative to the case
        voidFraction  centre;            // centre | divided
        locate        auto;              // auto | structured | general
        minPorosity   0.1;               // floor of n in the fluid equations
        ddtPorosity   on;                // dn/dt in continuity
        quietDem      on;                // DEM screen output of runs to log only
        demLog        "log.liggghts";
        demVariables  { name value; }    // passed to LIGGGHTS as -var name value

    Restart: at every write time the DEM state goes to demRestart/<time>.restart
    in the case; a run started from a later time (startFrom latestTime) passes
    -var restarted 1 -var restart_file <that file> to the script, which reads it
    instead of creating the particles (README, "Restart").

SourceFiles
    demCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_H
#define demCoupling_H

#include "fvCFD.H"

#include <memory>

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
        scalar minPorosity_;
        bool ddtPorosity_;

        soilcfd::Timers timers_;
        std::unique_ptr<soilcfd::DemEngine> dem_;
        std::unique_ptr<soilcfd::CellLocator> locator_;
        std::unique_ptr<soilcfd::VoidFractionModel> voidFraction_;
        std::unique_ptr<soilcfd::CouplingMap> map_;
        soilcfd::CellExchange cells_;
        label inFluid_;
        label clampedCells_;
        label steps_;
        autoPtr<OFstream> couplingLog_;   // coupling.csv: one row per CFD step (master)


    // Private Member Functions

        //- Unknown keywords are typos: name them and list the allowed ones
        void checkKeywords() const;

        //- Where the DEM state of time `timeName` is kept: demRestart/ in the case
        fileName restartFile(const word& timeName) const;

        //- On a restarted run, the DEM must have read the restart of this time
        void checkResumed(const fileName& restart) const;

        //- Particles -> cells: porosity, drag force density, K
        void mapToCells(volScalarField& n, volVectorField* F, volScalarField* K);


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

        //- Porosity of the initial packing and the fluid state it sees first
        void initialise
        (
            volScalarField& n,
            const volVectorField& U,
            const volScalarField& p
        );

        //- One DEM sub-cycle, then particles -> cells
        void evolve(volScalarField& n, volVectorField& F, volScalarField& K);

        //- Cells -> particles: fluid state frozen for the next sub-cycle
        void sampleFluid
        (
            const volVectorField& U,
            const volScalarField& n,
            const volScalarField& p
        );

        //- dn/dt for continuity (zero if ddtPorosity is off)
        tmp<volScalarField> ddtPorosity(const volScalarField& n) const;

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
            return inFluid_;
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
