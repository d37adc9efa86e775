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
