// A run that would compute nothing ends at once with `End` and exit 0: say why instead. A
// resumed run that is already at its end time is complete (exit 0, said so); an end time
// before the start is a mistake.
if (runTime.stopAt() == Time::stopAtControls::saEndTime)
{
    const scalar end = runTime.endTime().value();
    const scalar halfStep = 0.5*runTime.deltaTValue();
    if (runTime.value() > 0 && mag(end - runTime.value()) <= halfStep)
    {
        Info<< "soilFoam: the run is complete: it starts at t = " << runTime.timeName()
            << ", its endTime (system/controlDict). Nothing to compute; set a later endTime"
               " to go on.\n" << endl;
        if (mpiInitialisedHere)
        {
            MPI_Finalize();
            return 0;
        }
        Pstream::exit(0);  // -parallel: OpenFOAM's MPI
    }
    if (!(end > runTime.value() + halfStep))
    {
        const std::string start
        (
            runTime.timeName() + " (startFrom "
          + runTime.controlDict().lookupOrDefault<word>("startFrom", "startTime") + ")"
        );
        couplingFatal
        (
            "system/controlDict: endTime = " + soilcfd::formatNumber(end)
          + (
                end > runTime.value()
              ? " is less than half a CFD step (deltaT " + soilcfd::formatNumber(runTime.deltaTValue())
                + ") after the start time " + start + ": nothing would be computed. Set endTime"
                  " to at least " + soilcfd::formatNumber(runTime.value() + runTime.deltaTValue())
              : " is not after the start time " + start + ": nothing would be computed. Set"
                " endTime later than " + runTime.timeName()
            )
        );
    }
}
