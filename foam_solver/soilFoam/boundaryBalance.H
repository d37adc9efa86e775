/*---------------------------------------------------------------------------*\
Function
    Foam::checkBoundaryBalance

Description
    The pore water's volume balance over the whole mesh after the pressure
    solve: what the boundary lets in less what it lets out must be what the
    grains free, -integral(dn/dt dV). A consistent set of conditions satisfies
    it to the pressure solver's tolerance. Conditions that cannot satisfy it
    (no patch where the water can leave, fixed velocities that do not add up)
    leave the pressure equation without a solution, and the solver returns one
    that violates continuity without saying so: the run is stopped, with the
    fluxes per patch.

    Foam::checkOverspecifiedPatches refuses, before the run, the one
    combination that satisfies the balance but not the user: a patch where
    both U and p are fixed values (the pressure then sets the flux, and the
    fixed velocity is not what flows).

\*---------------------------------------------------------------------------*/

#ifndef boundaryBalance_H
#define boundaryBalance_H

#include "fvCFD.H"

namespace Foam
{

//- Stops the run (couplingFatal) if the boundary's net flux and the grains'
//  dn/dt differ by more than `tolerance` of the largest of the flux in and
//  out, the volume the grains free or take, and the flow through a
//  cross-section of the mesh (and by more than 1e-10 of the mesh's volume per
//  time step: round-off).
void checkBoundaryBalance
(
    const surfaceScalarField& phi,
    const volScalarField& ddtPorosity,
    const scalar tolerance
);

//- Refuses (couplingFatal) a patch with a fixed U (fixedValue and the
//  conditions made from it) and a fixed p at once.
void checkOverspecifiedPatches
(
    const volVectorField& U,
    const volScalarField& p
);

}

#endif
