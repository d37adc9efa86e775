/*---------------------------------------------------------------------------*\
Class
    Foam::couplingExchange

Description
    The fields and the particles, both ways, through the host-free adapter
    (soilcfd::CouplingMap): particles -> cells (porosity, floored at
    minPorosity, drag force density, K), cells -> particles (the velocity the
    face fluxes carry, the porosity, grad p for model A), dn/dt for
    continuity, and the reductions of the fields the interval is decided from
    (max |U|/h, the pressure's change since the step before, the porosity's).
    The particles get their cell's values or, with an interpolation scheme
    other than cell (couplingProperties: interpolation), the values at their
    centres (fluidInterpolation).

SourceFiles
    couplingExchange.C

\*---------------------------------------------------------------------------*/

#ifndef couplingExchange_H
#define couplingExchange_H

#include "fvCFD.H"

#include "soilcfd/adaptive_coupling.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/dem_engine.hpp"
#include "soilcfd/porosity_flicker.hpp"
#include "soilcfd/timers.hpp"

namespace Foam
{

class couplingExchange
{
    // Private data

        const fvMesh& mesh_;
        soilcfd::DemEngine& dem_;
        soilcfd::CouplingMap& map_;
        soilcfd::Timers& timers_;
        const scalar rho_;

        //- Floor of n in the fluid equations
        const scalar minPorosity_;

        //- dn/dt in continuity
        const bool ddtPorosity_;

        //- How the fluid state reaches the particles: cell, or an OpenFOAM
        //  interpolation scheme
        const word interpolation_;

        soilcfd::CellExchange cells_;

        //- Cube root of each cell's volume [m]
        const scalarField cellSize_;

        //- Particles a cell holds, over all ranks (last mapping)
        label inFluid_;

        //- Cells of this rank clamped to minPorosity (last mapping)
        label clampedCells_;

        //- Cells clamped when last said (reportClamped)
        label clampedReported_;

        //- Largest |dn| of a cell in the last mapping, over all ranks
        scalar porosityChange_;

        //- Cells whose porosity flips back and forth (a limit cycle)
        soilcfd::PorosityFlicker flicker_;

        //- The worst such cell's jump in the last mapping, over all ranks
        //  (0: none), and its centre
        scalar porosityFlicker_;
        soilcfd::Vec3 flickerAt_;

        //- p of the step before
        scalarField pressureBefore_;


    // Private Member Functions

        //- porosityFlicker_ and flickerAt_ from every rank's flicker_
        void reduceFlicker();


public:

    couplingExchange
    (
        const fvMesh& mesh,
        soilcfd::DemEngine& dem,
        soilcfd::CouplingMap& map,
        soilcfd::Timers& timers,
        const scalar rho,
        const scalar minPorosity,
        const bool ddtPorosity,
        const word& interpolation
    );


    // Member Functions

        //- Particles -> cells: porosity, and (if given) drag force density, K
        void mapToCells(volScalarField& n, volVectorField* F, volScalarField* K);

        //- The cells clamped to minPorosity: said the first time, then only
        //  when their number doubles
        void reportClamped();

        //- Cells -> particles: fluid state frozen for the next sub-cycle (see
        //  demCoupling::sampleFluid)
        void sampleFluid
        (
            const surfaceScalarField& phi,
            const volScalarField& n,
            const volScalarField& p
        );

        //- The pressure the next step's change is measured against
        void rememberPressure(const volScalarField& p);

        //- Into `step`: max |U|/h, the porosity change of the last mapping,
        //  max |p| and max |p - p_before| (then p becomes p_before)
        void measure
        (
            const volVectorField& U,
            const volScalarField& p,
            soilcfd::CouplingStep& step
        );

        //- dn/dt for continuity (zero if ddtPorosity is off)
        tmp<volScalarField> ddtPorosity(const volScalarField& n) const;

        label particlesInFluid() const
        {
            return inFluid_;
        }

        //- Cube root of each cell's volume [m]
        const scalarField& cellSize() const
        {
            return cellSize_;
        }
};

} // End namespace Foam

#endif
