// Momentum, conservative in n U with the continuity residual removed, drag implicit:
//   S/rho = -F_p/(rho V) - (K/rho)(U - U_n)
volScalarField nuEff("nuEff", (modelA ? porosity : unity)*nu);
volScalarField Krho("Krho", Ksl/rho);

fvVectorMatrix UEqn
(
    fvm::ddt(porosity, U)
  + fvm::div(phi, U)
  - fvm::Sp(fvc::ddt(porosity) + fvc::div(phi), U)
  - fvm::laplacian(nuEff, U)
 ==
  - fvm::Sp(Krho, U)
  + Krho*U.oldTime()
  - particleForce/rho
);

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == -(modelA ? porosity : unity)*fvc::grad(p));
}
