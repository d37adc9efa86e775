/*---------------------------------------------------------------------------*\
Class
    Foam::couplingReport

Description
    What the coupling tells of itself: one row per CFD step in
    coupling_<start time>.csv in the case (master), and at the end of the run
    the steps coupled, what set the interval, the guards' summary, the timing
    breakdown, the coupling's own cost against the rest, memory and (in
    parallel) the exchange's traffic per rank.

SourceFiles
    couplingReport.C

\*---------------------------------------------------------------------------*/

#ifndef couplingReport_H
#define couplingReport_H

#include "fvCFD.H"
#include "OFstream.H"

#include "soilcfd/adaptive_coupling.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/dem_engine.hpp"
#include "soilcfd/timers.hpp"

namespace Foam
{

class couplingReport
{
    // Private data

        const fvMesh& mesh_;
        soilcfd::DemEngine& dem_;
        const soilcfd::Timers& timers_;

        //- coupling_<start>.csv: one row per CFD step (master)
        autoPtr<OFstream> log_;

        //- Each rank's exchange traffic per coupling step (parallel runs):
        //  processorN/exchange_<start time>.csv
        autoPtr<OFstream> trafficLog_;

        //- CFD steps coupled by this run
        label steps_;

        //- DEM steps run by this run, over all sub-cycles
        label demSteps_;


    // Private Member Functions

        //- The per-step drag's and the exchange's cost against the rest
        void reportCouplingCost(const scalar wallSeconds) const;

        //- One row of this rank's exchange_<start>.csv
        void logTraffic(const soilcfd::StepTraffic& s);


public:

    couplingReport
    (
        const fvMesh& mesh,
        soilcfd::DemEngine& dem,
        const soilcfd::Timers& timers
    );


    // Member Functions

        //- A sub-cycle of `demSteps` DEM steps was run
        void subCycled(const label demSteps)
        {
            ++steps_;
            demSteps_ += demSteps;
        }

        //- One row of coupling_<start>.csv: the sub-cycle of `lastSteps` just
        //  run, what the exchange saw, the rates and the next interval
        void logStep
        (
            const soilcfd::CouplingDecision& d,
            const label lastSteps,
            const soilcfd::CouplingMap& map,
            const volScalarField& n
        );

        //- Timing breakdown and summary at the end of the run
        void finish
        (
            const scalar wallSeconds,
            const soilcfd::AdaptiveCoupling& interval,
            const soilcfd::CouplingMap& map
        ) const;
};

} // End namespace Foam

#endif
