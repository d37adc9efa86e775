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
    if (UcellPoint_ && ncellPoint_ && (!wantGradP || gradPcellPoint_))
    {
        const cellPointWeight w(mesh_, p, cell);
        const vector u = UcellPoint_->interpolate(w);
        U[0] = u.x();
        U[1] = u.y();
        U[2] = u.z();
        porosity = ncellPoint_->interpolate(w);
        if (wantGradP)
        {
            const vector g = gradPcellPoint_->interpolate(w);
            gradP[0] = g.x();
            gradP[1] = g.y();
            gradP[2] = g.z();
        }
        return;
    }
    const vector u = U_->interpolate(p, cell);
    U[0] = u.x();
    U[1] = u.y();
    U[2] = u.z();
    porosity = n_->interpolate(p, cell);
    if (wantGradP)
    {
        const vector g = gradP_->interpolate(p, cell);
        gradP[0] = g.x();
        gradP[1] = g.y();
        gradP[2] = g.z();
    }
}


// ************************************************************************* //
