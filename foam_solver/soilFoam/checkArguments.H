// Before OpenFOAM reads its arguments: two launches it would end with a stack trace or an
// obscure message.
//   - `-parallel` on one rank (no mpirun): OpenFOAM aborts in its MPI start-up;
//   - a case whose path holds white space: OpenFOAM's file names cannot;
//   - `-case` naming another folder than the one soilFoam starts in: LIGGGHTS reads the
//     script's paths (and couplingProperties' demScript) from where it runs.
{
    bool parallel = false;
    std::string casePath;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a(argv[i]);
        if (a == "-parallel") parallel = true;
        if (a == "-case" && i + 1 < argc) casePath = argv[i + 1];
    }
    // Open MPI's mpirun tells each rank the size of the job
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (parallel && (!size || std::string(size) == "1"))
    {
        std::fprintf
        (
            stderr,
            "ERROR: soilFoam -parallel runs on one rank here: start it with"
            " `mpirun -np N soilFoam -parallel` (N > 1, after decomposePar), or drop"
            " -parallel to run on one rank\n"
        );
        return 1;
    }
    char cwd[4096];
    const std::string here(getcwd(cwd, sizeof cwd) ? cwd : "");
    if (!casePath.empty())
    {
        char* real = realpath(casePath.c_str(), nullptr);
        const bool elsewhere = real && here != real;
        std::free(real);
        if (elsewhere)
        {
            std::fprintf
            (
                stderr,
                "ERROR: soilFoam -case %s: start soilFoam inside the case folder instead"
                " (cd %s && soilFoam): the LIGGGHTS script and the paths it names are"
                " relative to the folder soilFoam starts in\n",
                casePath.c_str(), casePath.c_str()
            );
            return 1;
        }
    }
    else
    {
        casePath = here;
    }
    if (casePath.find_first_of(" \t\n") != std::string::npos)
    {
        std::fprintf
        (
            stderr,
            "ERROR: the case's path '%s' holds white space, which OpenFOAM's file names"
            " cannot; move or rename the case\n",
            casePath.c_str()
        );
        return 1;
    }
}
