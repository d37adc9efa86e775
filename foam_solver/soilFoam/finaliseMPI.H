if (mpiInitialisedHere)
{
    coupling.shutdown();
    MPI_Finalize();
}
