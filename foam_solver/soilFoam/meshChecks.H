/*---------------------------------------------------------------------------*\
Function
    Foam::warnNonOrthogonalMesh

Description
    soilFoam is tested on orthogonal hexahedra (blockMesh's, graded or not)
    only: a four-block mesh of 12.9 degrees non-orthogonality, which checkMesh
    passes, diverged within 7 ms with a floating-point exception, also with
    nNonOrthogonalCorrectors 2 (docs/user/limits.md). A mesh whose faces lean
    by more than a degree from the line between their cells' centres is
    warned of at the start, with the largest angle.

SourceFiles
    meshChecks.C

\*---------------------------------------------------------------------------*/

#ifndef meshChecks_H
#define meshChecks_H

#include "fvMesh.H"

namespace Foam
{

//- The largest angle between a face's normal and the line between its two
//  cells' centres, over all ranks and across coupled patches [degrees]
//  (checkMesh's "Mesh non-orthogonality Max")
scalar maxNonOrthogonality(const fvMesh& mesh);

//- A warning if maxNonOrthogonality exceeds one degree
void warnNonOrthogonalMesh(const fvMesh& mesh);

} // End namespace Foam

#endif
