// system/controlDict before Time reads it: OpenFOAM divides by writeInterval and counts
// steps of deltaT, so 0, a negative value or NaN would end in a floating-point exception.
try
{
    caseChecks::checkControlDict(args.rootPath()/args.globalCaseName());
}
catch (const soilcfd::ConfigError& e)
{
    couplingFatal(e.what());
}
