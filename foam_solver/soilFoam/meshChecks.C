/*---------------------------------------------------------------------------*\
    soilFoam: Foam::warnNonOrthogonalMesh -- the mesh kinds soilFoam is tested on
\*---------------------------------------------------------------------------*/

#include "meshChecks.H"
#include "polyMeshTools.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::maxNonOrthogonality(const fvMesh& mesh)
{
    // checkMesh's own measure: the cosine of each internal and coupled face's angle (1 on
    // the other boundary faces), the neighbours across processor and cyclic patches
    // included
    const scalar minCos = gMin
    (
        polyMeshTools::faceOrthogonality(mesh, mesh.faceAreas(), mesh.cellCentres())()
    );
    return radToDeg(std::acos(max(-1.0, min(1.0, minCos))));
}


void Foam::warnNonOrthogonalMesh(const fvMesh& mesh)
{
    const scalar angle = maxNonOrthogonality(mesh);
    if (angle > 1)
    {
        Info<< nl << "Warning: constant/polyMesh: the mesh is non-orthogonal (" << angle
            << " degrees at most, checkMesh's 'Mesh non-orthogonality Max'). soilFoam is"
               " tested on orthogonal hexahedra only, and a mesh of 12.9 degrees diverged"
               " within 7 ms (docs/user/limits.md). Use orthogonal hexahedra (blockMesh"
               " blocks, graded if need be)" << nl << endl;
    }
}


// ************************************************************************* //
