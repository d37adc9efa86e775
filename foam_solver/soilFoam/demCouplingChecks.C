/*---------------------------------------------------------------------------*\
    soilFoam: Foam::demCoupling -- what the grains and the mesh must agree on
    at the start
\*---------------------------------------------------------------------------*/

#include "demCoupling.H"
#include "couplingFatal.H"
#include "soilcfd/mesh_cover.hpp"

#include <cmath>
#include <cstdio>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Grains of one kind outside the mesh, over all ranks: their number, and the first by id
// with its position
struct OutsideGrains
{
    Foam::label count = 0;
    double firstId = 1e300;
    double x[3] = {0, 0, 0};

    void add(const double id, const double* p)
    {
        ++count;
        if (id < firstId)
        {
            firstId = id;
            for (int k = 0; k < 3; ++k) x[k] = p[k];
        }
    }

    void reduce()
    {
        count = Foam::returnReduce(count, Foam::sumOp<Foam::label>());
        struct IdOnRank
        {
            double id;
            int rank;
        };
        const IdOnRank mine{firstId, Foam::Pstream::myProcNo()};
        IdOnRank best;
        MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, MPI_COMM_WORLD);
        firstId = best.id;
        if (Foam::Pstream::parRun())
        {
            MPI_Bcast(x, 3, MPI_DOUBLE, best.rank, MPI_COMM_WORLD);
        }
    }

    std::string describe(const Foam::label total, const Foam::boundBox& bb) const
    {
        char line[320];
        std::snprintf
        (
            line, sizeof line,
            "%d of %d grains lie outside the CFD mesh at the start (first: id %.0f at"
            " (%g, %g, %g) m; mesh from (%g, %g, %g) to (%g, %g, %g) m)",
            int(count), int(total), firstId, x[0], x[1], x[2],
            bb.min().x(), bb.min().y(), bb.min().z(),
            bb.max().x(), bb.max().y(), bb.max().z()
        );
        return line;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::demCoupling::reportGrainsOutside
(
    const soilcfd::LocalParticles& local
) const
{
    // After the first sampling a grain's record names its cell, 0 if none holds it.
    // Outside the mesh, a grain above it falls in (air above the water); one beside or
    // below it never does.
    const soilcfd::Vec3 g = dem_->gravityVector();
    OutsideGrains above, beside;
    for (int i = 0; i < local.count; ++i)
    {
        const double* f = local.fluid + i*soilcfd::FluidRecord::size;
        if (f[soilcfd::FluidRecord::Cell] != 0) continue;
        const double id = local.id ? double(local.id[i]) : double(i + 1);
        const double* p = local.x + 3*i;
        if (soilcfd::fallsIntoBox(soilcfd::load3(p), g, meshBox_)) above.add(id, p);
        else beside.add(id, p);
    }
    above.reduce();
    beside.reduce();
    const label total = label(dem_->globalCount());
    const boundBox& bb = mesh_.bounds();
    reportScaleMismatch();
    if (beside.count > 0)
    {
        couplingFatal
        (
            beside.describe(total, bb) + ", beside or below it: they would never reach"
            " the fluid. Make the mesh cover the DEM region or move the grains"
        );
    }
    if (above.count > 0)
    {
        Info<< nl << "Warning: " << above.describe(total, bb).c_str()
            << ", above it: they feel no fluid until they fall into it, which is right"
               " for grains in air above the water. If they should be in the fluid,"
               " make the mesh cover the DEM region or move the grains" << nl << endl;
    }
}


// The drag closures take the porosity of the grain's cell, an average over that cell (or
// the model's kernel). A cell of under two diameters holds only a few grains, so its
// porosity jumps as each enters or leaves, and the closures, steep in n, turn that scatter
// into a bias: on a graded mesh of 1-3.6 d a frozen packing's pressure drop came out 55 %
// high, with cells of 2.5-5 d 3-7 % low (docs/user/limits.md). Nothing else notices it.
// A mesh one cell across in two directions is a 1D model (the consolidation column, one
// sphere wide): its porosity is the tube's by design, and its cells may be a sphere across.
namespace
{
    const double minCellDiameters = 2.0;
}


void Foam::demCoupling::startFineCellWatch()
{
    watchingFineCells_ = !oneCellAcross();
    if (watchingFineCells_)
    {
        map_->watchFineCells(exchange_->cellSize().cdata(), minCellDiameters);
    }
}


void Foam::demCoupling::watchFineCells()
{
    // the count is over all ranks, so every rank takes the same branch
    if (!watchingFineCells_ || map_->fineCellGrains() == 0) return;
    watchingFineCells_ = false;
    const label count = label(map_->fineCellGrains());
    const soilcfd::FinestGrain finest = map_->finestGrain();
    map_->watchFineCells(nullptr, 0);
    // A model whose kernel reaches beyond the cell (smooth, hat) can be widened instead
    const double kernelWidth = voidFraction_->averagingLength(0, finest.diameter/2);
    const word model = settings_.text("voidFraction");
    Info<< nl << "Warning: at t = " << mesh_.time().value() << " s, "
        << count << " of " << exchange_->particlesInFluid()
        << " grains in the fluid lie "
        << (kernelWidth > 0 ? "where the porosity (the cell, or the model's kernel where wider)"
                              " averages over less than " : "in cells smaller than ")
        << minCellDiameters
        << " of their diameters (the finest: a grain of " << finest.diameter << " m at ("
        << finest.at.x << ", " << finest.at.y << ", " << finest.at.z
        << ") m whose porosity averages over " << finest.length << " m, "
        << std::round(100*finest.ratio)/100 << " diameters; voidFraction " << model
        << "). The drag takes the porosity at the grain, and so small a volume holds too"
           " few grains for it to be an average: with cells of 1-3.6 diameters a packing's"
           " pressure drop came out 55 % too high (docs/user/limits.md). ";
    if (kernelWidth > 0)
    {
        Info<< "Coarsen the mesh, or widen the kernel of voidFraction " << model
            << ": it averages over " << kernelWidth << " m there, and "
            << minCellDiameters << " diameters are " << minCellDiameters*finest.diameter
            << " m";
    }
    else
    {
        Info<< "Coarsen the mesh where the grains are (the seed paper's cells are 5-10"
               " diameters; voidFraction smooth averages over its kernel instead of the"
               " cell)";
    }
    Info<< nl << endl;
}


bool Foam::demCoupling::oneCellAcross() const
{
    const boundBox& whole = mesh_.bounds();
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    bool spans[3] = {true, true, true};   // every cell spans the whole mesh along the axis
    forAll(cellPoints, c)
    {
        const boundBox bb(points, cellPoints[c], false);
        for (direction k = 0; k < 3; ++k)
        {
            const scalar tol = 1e-6*whole.span()[k];
            if (bb.min()[k] > whole.min()[k] + tol || bb.max()[k] < whole.max()[k] - tol)
            {
                spans[k] = false;
            }
        }
    }
    label axes = 0;
    for (direction k = 0; k < 3; ++k)
    {
        axes += returnReduce(spans[k], andOp<bool>()) ? 1 : 0;
    }
    return axes >= 2;
}


// A mesh in millimetres beside a DEM in metres (blockMeshDict's scale forgotten) still
// holds the grains, so nothing else would notice: an extent a hundred times the DEM box's,
// or a hundredth of it, is said.
void Foam::demCoupling::reportScaleMismatch() const
{
    double lo[3], hi[3];
    dem_->box(lo, hi);
    const boundBox& bb = mesh_.bounds();
    for (direction k = 0; k < 3; ++k)
    {
        const double dem = hi[k] - lo[k];
        const double cfd = bb.max()[k] - bb.min()[k];
        if (dem > 0 && cfd > 0 && (cfd > 100*dem || cfd < 0.01*dem))
        {
            Info<< nl << "Warning: along " << "xyz"[k] << " the CFD mesh spans " << cfd
                << " m and the DEM box " << dem << " m (" << cfd/dem << " times): are both"
                   " in metres? (blockMeshDict: scale or convertToMeters; the script: units"
                   " si)" << nl << endl;
            return;
        }
    }
}


// ************************************************************************* //
