/*---------------------------------------------------------------------------*\
    soilFoam: Foam::checkBoundaryBalance -- continuity over the whole mesh
\*---------------------------------------------------------------------------*/

#include "boundaryBalance.H"
#include "couplingFatal.H"
#include "fixedValueFvPatchFields.H"

#include <sstream>

void Foam::checkBoundaryBalance
(
    const surfaceScalarField& phi,
    const volScalarField& ddtPorosity,
    const scalar tolerance
)
{
    const fvMesh& mesh = phi.mesh();
    scalar in = 0, out = 0;
    scalarList patchNet(mesh.boundary().size(), scalar(0));
    forAll(phi.boundaryField(), patchi)
    {
        if (phi.boundaryField()[patchi].coupled())
        {
            continue;  // processor and cyclic faces are inside the domain
        }
        for (const scalar f : phi.boundaryField()[patchi])
        {
            (f > 0 ? out : in) += mag(f);
            patchNet[patchi] += f;
        }
    }
    const scalar freed = 0.0 - gSum(ddtPorosity.primitiveField()*mesh.V().field());
    const scalar grainsMove = gSum(mag(ddtPorosity.primitiveField())*mesh.V().field());
    reduce(in, sumOp<scalar>());
    reduce(out, sumOp<scalar>());
    Pstream::listCombineGather(patchNet, plusEqOp<scalar>());
    const scalar scale = max(max(in, out), grainsMove);
    const scalar imbalance = mag(out - in - freed);
    if (!(imbalance > tolerance*scale))
    {
        return;  // also when nothing flows (scale 0)
    }
    std::ostringstream msg;
    msg.precision(4);
    msg << "the pore water's volume does not balance at t = " << mesh.time().timeName()
        << ": the boundary lets in " << in << " m^3/s and out " << out << " m^3/s, the grains free "
        << freed << " m^3/s, so " << imbalance << " m^3/s (" << 100*imbalance/scale
        << " %) is lost or made. Net outflow per patch:";
    forAll(patchNet, patchi)
    {
        if (!phi.boundaryField()[patchi].coupled())
        {
            msg << " " << mesh.boundary()[patchi].name() << " " << patchNet[patchi];
        }
    }
    msg << ". The boundary conditions in 0/U and 0/p leave the pressure equation without a"
           " solution: give the water a way out (a patch with p fixedValue, as the examples'"
           " top), or make fixed velocities add up (docs/user/boundary-conditions.md)";
    couplingFatal(msg.str());
}

void Foam::checkOverspecifiedPatches
(
    const volVectorField& U,
    const volScalarField& p
)
{
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& Ub = U.boundaryField()[patchi];
        const fvPatchScalarField& pb = p.boundaryField()[patchi];
        if (isA<fixedValueFvPatchVectorField>(Ub) && isA<fixedValueFvPatchScalarField>(pb))
        {
            couplingFatal
            (
                "0/U and 0/p: patch '" + Ub.patch().name() + "' fixes both the velocity (U "
              + Ub.type() + ") and the pressure (p " + pb.type() + "); the pressure then sets"
                " the flux there and the fixed velocity does not flow. Fix one of them: for a"
                " given inflow U fixedValue (or interstitialInletVelocity) with p"
                " fixedFluxPressure, for a given pressure p fixedValue with U zeroGradient or"
                " pressureInletOutletVelocity (docs/user/boundary-conditions.md)"
            );
        }
    }
}


// ************************************************************************* //
