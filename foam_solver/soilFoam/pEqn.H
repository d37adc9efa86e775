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

constrainPressure(p, U, phiHbyA, Dp);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(Dp, p)
     ==
        fvc::div(phiHbyA) + coupling.ddtPorosity(porosity)
    );

    pEqn.setReference(pRefCell, pRefValue);
    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}


U = HbyA - rAU*(modelA ? porosity : unity)*fvc::grad(p);
U.correctBoundaryConditions();
