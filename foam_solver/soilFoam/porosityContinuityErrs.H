// Continuity error with the porosity change: dn/dt + div(phi) should vanish.
{
    volScalarField contErr(coupling.ddtPorosity(porosity) + fvc::div(phi));
    const scalar sumLocalContErr =
        runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr =
        runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();
    if (pimple.finalInnerIter() && pimple.finalIter())
    {
        if (false) Info
            << "time step continuity errors : sum local = " << sumLocalContErr
            << ", global = " << globalContErr << endl;
    }
}
