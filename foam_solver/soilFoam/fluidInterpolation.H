/*---------------------------------------------------------------------------*\
Class
    Foam::fluidInterpolation

Description
    The fluid state at a particle's centre by one of OpenFOAM's interpolation
    schemes (couplingProperties: interpolation, e.g. cellPoint): U, n and, for
    model A, grad p, each through interpolation<Type>::New on the fields of
    this coupling step. The adapter calls sample() for each particle on the
    rank that holds its centre (soilcfd::FluidSampler). With cellPoint the
    particle's tetrahedron and weights are found once and serve every field
    (OpenFOAM's interpolate(position, cell) searches the cell's tetrahedra
    again for each field).

SourceFiles
    fluidInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef fluidInterpolation_H
#define fluidInterpolation_H

#include "fvCFD.H"
#include "interpolation.H"
#include "interpolationCellPoint.H"

#include "soilcfd/coupling_map.hpp"

namespace Foam
{

class fluidInterpolation
:
    public soilcfd::FluidSampler
{
    autoPtr<interpolation<vector>> U_;
    autoPtr<interpolation<scalar>> n_;
    autoPtr<interpolation<vector>> gradP_;

    // The same interpolations when they are cellPoint (else null): one weight for all
    const polyMesh& mesh_;
    const interpolationCellPoint<vector>* UcellPoint_;
    const interpolationCellPoint<scalar>* ncellPoint_;
    const interpolationCellPoint<vector>* gradPcellPoint_;

public:

    //- gradP may be null (model B: the particles do not feel it)
    fluidInterpolation
    (
        const word& scheme,
        const volVectorField& U,
        const volScalarField& n,
        const volVectorField* gradP
    );

    void sample
    (
        int cell,
        soilcfd::Vec3 x,
        double* U,
        double& porosity,
        double* gradP
    ) const override;
};

} // End namespace Foam

#endif
