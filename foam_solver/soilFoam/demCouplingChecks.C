/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- what the grains and the mesh must agree on
    at the start
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"

#include <cstdio>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::reportGrainsOutside
(
    const soilcfd::LocalParticles& local
) const
{
    // After the first sampling a grain's record names its cell, 0 if none holds it
    label outside = 0;
    long long firstId = -1;
    double x[3] = {0, 0, 0};
    for (int i = 0; i < local.count; ++i)
    {
        const double* f = local.fluid + i*soilcfd::FluidRecord::size;
        if (f[soilcfd::FluidRecord::Cell] != 0) continue;
        ++outside;
        const long long id = local.id ? local.id[i] : i + 1;
        if (firstId < 0 || id < firstId)
        {
            firstId = id;
            for (int k = 0; k < 3; ++k) x[k] = local.x[3*i + k];
        }
    }
    const label total = label(dem_->globalCount());
    outside = returnReduce(outside, sumOp<label>());
    if (outside == 0)
    {
        return;
    }
    // The first grain by id over all ranks, and its position
    struct IdOnRank
    {
        double id;
        int rank;
    };
    const IdOnRank mine{firstId < 0 ? 1e300 : double(firstId), Pstream::myProcNo()};
    IdOnRank best;
    MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, MPI_COMM_WORLD);
    if (Pstream::parRun())
    {
        MPI_Bcast(x, 3, MPI_DOUBLE, best.rank, MPI_COMM_WORLD);
    }
    const boundBox& bb = mesh_.bounds();
    char line[512];
    std::snprintf
    (
        line, sizeof line,
        "%d of %d grains lie outside the CFD mesh at the start (first: id %.0f at"
        " (%g, %g, %g) m; mesh from (%g, %g, %g) to (%g, %g, %g) m). They feel no fluid"
        " until they enter it, which is right for grains in air above the water. If they"
        " should be in the fluid, make the mesh cover the DEM region or move the grains",
        int(outside), int(total), best.id, x[0], x[1], x[2],
        bb.min().x(), bb.min().y(), bb.min().z(), bb.max().x(), bb.max().y(), bb.max().z()
    );
    Info<< nl << "Warning: " << line << nl << endl;
}


// ************************************************************************* //
