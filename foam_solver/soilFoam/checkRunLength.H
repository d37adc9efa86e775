// A run that would compute nothing ends at once with `End` and exit 0: say why instead.
if
(
    runTime.stopAt() == Time::stopAtControls::saEndTime
 && !(runTime.endTime().value() > runTime.value() + 0.5*runTime.deltaTValue())
)
{
    couplingFatal
    (
        "system/controlDict: endTime = " + soilcfd::formatNumber(runTime.endTime().value())
      + " is not after the start time " + runTime.timeName() + " (startFrom "
      + runTime.controlDict().lookupOrDefault<word>("startFrom", "startTime")
      + "): nothing would be computed. Set endTime later than " + runTime.timeName()
    );
}
