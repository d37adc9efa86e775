/*---------------------------------------------------------------------------*\
    soilFoam: Foam::fluidInterpolation -- the fluid state at a particle's centre
\*---------------------------------------------------------------------------*/

#include "fluidInterpolation.H"
#include "cellPointWeight.H"

Foam::fluidInterpolation::fluidInterpolation
(
    const word& scheme,
    const volVectorField& U,
    const volScalarField& n,
    const volVectorField* gradP
)
:
    U_(interpolation<vector>::New(scheme, U)),
    n_(interpolation<scalar>::New(scheme, n)),
    mesh_(U.mesh()),
    UcellPoint_(dynamic_cast<const interpolationCellPoint<vector>*>(U_.get())),
    ncellPoint_(dynamic_cast<const interpolationCellPoint<scalar>*>(n_.get())),
    gradPcellPoint_(nullptr)
{
    if (gradP)
    {
        gradP_ = interpolation<vector>::New(scheme, *gradP);
        gradPcellPoint_ = dynamic_cast<const interpolationCellPoint<vector>*>(gradP_.get());
    }
}


void Foam::fluidInterpolation::sample
(
    int cell,
    soilcfd::Vec3 x,
    double* U,
    double& porosity,
    double* gradP
) const
{
    const point p(x.x, x.y, x.z);
    const bool wantGradP = gradP && gradP_.valid();
    vector u, g(Zero);
    if (UcellPoint_ && ncellPoint_ && (!wantGradP || gradPcellPoint_))
    {
        const cellPointWeight w(mesh_, p, cell);
        u = UcellPoint_->interpolate(w);
        porosity = ncellPoint_->interpolate(w);
        if (wantGradP) g = gradPcellPoint_->interpolate(w);
    }
    else
    {
        u = U_->interpolate(p, cell);
        porosity = n_->interpolate(p, cell);
        if (wantGradP) g = gradP_->interpolate(p, cell);
    }
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        U[k] = u[k];
        if (wantGradP) gradP[k] = g[k];
    }
}


// ************************************************************************* //
