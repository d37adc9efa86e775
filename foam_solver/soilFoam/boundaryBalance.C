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
    // The patches every rank has (its processor patches come after them, their number its own)
    const label nPatches = mesh.boundaryMesh().nNonProcessor();
    scalarList patchNet(nPatches, scalar(0));
    for (label patchi = 0; patchi < nPatches; ++patchi)
    {
        if (phi.boundaryField()[patchi].coupled())
        {
            continue;  // cyclic faces are inside the domain
        }
        for (const scalar f : phi.boundaryField()[patchi])
        {
            (f > 0 ? out : in) += mag(f);
            patchNet[patchi] += f;
        }
    }
    // This rank's parts of the sums below, added over the ranks in one reduction
    const scalarField dndtV(ddtPorosity.primitiveField()*mesh.V().field());
    scalarList sums
    ({
        in, out, 0.0 - sum(dndtV), sum(mag(dndtV)), sum(mag(phi.primitiveField())),
        scalar(mesh.nCells()), sum(mesh.V().field())
    });
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    in = sums[0];
    out = sums[1];
    const scalar freed = sums[2];
    const scalar grainsMove = sums[3];
    // The flow through a cross-section of the mesh (the internal faces' |flux| over the
    // cube root of the cell count) also sets the scale: where the boundary's flux is only
    // round-off (a closed tank, 1e-17 m^3/s) its imbalance is no fault
    const scalar crossSection = sums[4]/cbrt(sums[5]);
    const scalar scale = max(max(max(in, out), grainsMove), crossSection);
    const scalar imbalance = mag(out - in - freed);
    // Below a 1e-10 of the mesh's volume per step the sums are round-off (the first step of
    // a tank at rest: 1e-19 m^3/s), whatever their ratio
    const scalar roundOff = 1e-10*sums[6]/mesh.time().deltaTValue();
    if (!(imbalance > max(tolerance*scale, roundOff)))
    {
        return;  // also when nothing flows
    }
    // Every rank is here (the sums are global): the patches' nets for the message
    Pstream::listCombineGather(patchNet, plusEqOp<scalar>());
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
