// Pressure from continuity with dn/dt:  laplacian(n_f c_f rAU_f, p) = div(phiHbyA) + dn/dt
volScalarField rAU(1.0/UEqn.A());
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
surfaceScalarField porosityf("porosityf", fvc::interpolate(porosity));

// n plays the role that rho plays in a compressible solver's flux (phi = n U . S)
surfaceScalarField phiHbyA
(
    "phiHbyA",
    porosityf*fvc::flux(HbyA)
  + fvc::interpolate(porosity*rAU)*fvc::ddtCorr(porosity, U, phi)
);

// c = n in model A, 1 in model B
surfaceScalarField Dp("Dp", porosityf*(modelA ? porosityf : unityf)*fvc::interpolate(rAU));

// A fixedFluxPressure patch makes the face flux n_b U_b.S, n_b the porosity next to it (n in
// the role of a compressible solver's rho): U is interstitial on the patches as inside, so a
// fixed velocity lets in n_b U_b whatever the pressure's condition (interstitialInletVelocity,
// U_b = q / n_b, lets in the superficial q: docs/user/boundary-conditions.md).
constrainPressure(p, porosity, U, phiHbyA, Dp);

const tmp<volScalarField> dndt(coupling.ddtPorosity(porosity));
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p)
     ==
        fvc::div(phiHbyA) + dndt()
    );

    pEqn.setReference(pRefCell, pRefValue);
    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
        if (pimple.finalInnerIter())
        {
            checkBoundaryBalance(phi, dndt(), boundaryBalanceTolerance);
        }
    }
}


U = HbyA - rAU*(modelA ? porosity : unity)*fvc::grad(p);
U.correctBoundaryConditions();
