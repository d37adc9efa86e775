// LIGGGHTS needs MPI. With -parallel OpenFOAM has initialised it already; a serial
// OpenFOAM run has not, so do it here (and finalise it at the end, see finaliseMPI.H).
int mpiInitialisedHere = 0;
{
    int flag = 0;
    MPI_Initialized(&flag);
    if (!flag)
    {
        MPI_Init(&argc, &argv);
        mpiInitialisedHere = 1;
    }
}
// Several ranks without -parallel: each would solve the whole fluid while LIGGGHTS splits
// the grains between them (every grain's fluid counted once per rank).
if (mpiInitialisedHere)
{
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (ranks > 1)
    {
        const std::string n(std::to_string(ranks));
        couplingFatal
        (
            "soilFoam runs on " + n + " MPI ranks without -parallel: each rank would solve"
            " the whole fluid while LIGGGHTS splits the grains between them. Run decomposePar"
            " and `mpirun -np " + n + " soilFoam -parallel`, or run on one rank (`soilFoam`)"
        );
    }
}
