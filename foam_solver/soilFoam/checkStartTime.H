// OpenFOAM writes a time with more digits than timePrecision asks when it must (to tell two
// times apart), but looks for the start time under timePrecision's digits: say so before a
// field is missed.
if (runTime.value() > 0 && !isDir(runTime.timePath()))
{
    couplingFatal
    (
        "system/controlDict: the run starts at t = "
      + soilcfd::formatNumber(runTime.value()) + ", but timePrecision "
      + std::to_string(runTime.controlDict().lookupOrDefault<label>("timePrecision", 6))
      + " names that time " + runTime.timeName() + ", and there is no such time directory"
        " (OpenFOAM wrote it with more digits). Raise timePrecision so that "
      + soilcfd::formatNumber(runTime.value()) + " is written in full"
    );
}
