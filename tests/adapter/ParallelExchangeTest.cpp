// The point-to-point exchange against the serial mapping, on however many ranks the test
// runs (1 in the unit suite; 3 in `parallel_exchange_3_ranks`). The lattice is cut into z
// slabs, one per rank, and each particle is owned by rank i % size whatever its position,
// so most particles live on a rank that holds none of their cells: every rank must get
// exactly the volume, drag and beta the serial mapping gives its cells, and every
// particle the fluid state of the cell holding its centre: with the lattice locator, and
// with the general one (each rank's slab a mesh of its own) for the models that need no
// lattice.
#include <gtest/gtest.h>
#include <mpi.h>

#include <random>

#include "mesh_fixtures.hpp"
#include "model_settings.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/void_fraction.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {
namespace {

constexpr int kNx = 5, kNy = 4, kNz = 6, kParticles = 300, kSteps = 4;

struct Particles {
  std::vector<double> x, v, r, drag, fluid;
  LocalParticles view() {
    LocalParticles p;
    p.count = static_cast<int>(r.size());
    p.x = x.data(); p.v = v.data(); p.radius = r.data(); p.drag = drag.data(); p.fluid = fluid.data();
    p.stepsAccumulated = kSteps;
    return p;
  }
  void add(const double* xi, double ri, const double* di) {
    x.insert(x.end(), xi, xi + 3);
    v.insert(v.end(), 3, 0.0);
    r.push_back(ri);
    drag.insert(drag.end(), di, di + DragRecord::size);
    fluid.insert(fluid.end(), FluidRecord::size, 0.0);
  }
};

// `locate`: auto (the slabs are pieces of one lattice) or general.
void expectSerialResults(const std::string& model, const std::string& locate) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_LE(size, kNz) << "one slab of cells per rank at least";
  const int k0 = kNz * rank / size, k1 = kNz * (rank + 1) / size;

  // The same particles on every rank (same seed); rank i % size owns particle i.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ux(-0.3, kNx + 0.3), uy(-0.3, kNy + 0.3), uz(-0.3, kNz + 0.3),
      ur(0.1, 0.35), uf(-1, 1);
  Particles all, mine;
  std::vector<int> ownedIndex;
  for (int i = 0; i < kParticles; ++i) {
    const double xi[3] = {ux(rng), uy(rng), uz(rng)};
    const double ri = ur(rng);
    double di[DragRecord::size] = {};
    for (int k : {DragRecord::Fx, DragRecord::Fy, DragRecord::Fz}) di[k] = kSteps * uf(rng);
    di[DragRecord::Beta] = kSteps * std::abs(uf(rng));
    all.add(xi, ri, di);
    if (i % size == rank) { mine.add(xi, ri, di); ownedIndex.push_back(i); }
  }

  auto vf = VoidFractionRegistry::instance().create(model, "test", test::voidFractionSettings(model));
  Timers timers;
  // Serial reference on the whole lattice (cell id = lattice index).
  const PolyMesh whole = test::hexMesh({{0, 0, 0}, {1, 1, 1}, kNx, kNy, kNz});
  auto wholeLoc = makeLocator(whole, locate, "test");
  CouplingMap serial(*wholeLoc, *vf, MPI_COMM_SELF);
  CellExchange ref;
  ref.reset(whole.nCells());
  LocalParticles allView = all.view();
  serial.mapParticles(allView, ref, timers);

  // This rank's slab, placed in the whole lattice by the collective factory.
  const PolyMesh slab = test::hexMesh({{0, 0, double(k0)}, {1, 1, 1}, kNx, kNy, k1 - k0});
  auto loc = makeLocator(slab, locate, "test", MPI_COMM_WORLD);
  ASSERT_STREQ(loc->name(), locate == "auto" ? "structured" : "general");
  CouplingMap map(*loc, *vf, MPI_COMM_WORLD);
  CellExchange cells;
  cells.reset(slab.nCells());
  LocalParticles view = mine.view();
  map.mapParticles(view, cells, timers);
  EXPECT_EQ(map.particlesInFluid(), serial.particlesInFluid());
  for (int c = 0; c < slab.nCells(); ++c) {
    const int g = c + kNx * kNy * k0;  // lattice index of slab cell c
    EXPECT_NEAR(cells.particleVolume[c], ref.particleVolume[g], 1e-13) << "cell " << g;
    EXPECT_NEAR(cells.force[c].x, ref.force[g].x, 1e-12) << "cell " << g;
    EXPECT_NEAR(cells.force[c].z, ref.force[g].z, 1e-12) << "cell " << g;
    EXPECT_NEAR(cells.beta[c], ref.beta[g], 1e-12) << "cell " << g;
  }

  // Fluid fields as functions of the lattice index: each particle must get its centre's.
  std::vector<double> U(3 * slab.nCells()), por(slab.nCells());
  for (int c = 0; c < slab.nCells(); ++c) {
    const int g = c + kNx * kNy * k0;
    U[3 * c] = g; U[3 * c + 1] = -g; U[3 * c + 2] = 0.5 * g; por[c] = 0.4 + 0.001 * g;
  }
  map.sampleFluid({U.data(), por.data(), nullptr}, view, timers);
  for (std::size_t n = 0; n < ownedIndex.size(); ++n) {
    const double* s = &mine.fluid[FluidRecord::size * n];
    const int g = wholeLoc->locate(load3(&mine.x[3 * n]), -1);
    if (g < 0) { EXPECT_EQ(s[FluidRecord::Cell], 0.0) << "particle " << ownedIndex[n]; continue; }
    int expectRank = 0;  // the rank whose slab holds the centre's layer
    while (expectRank + 1 < size && kNz * (expectRank + 1) / size <= g / (kNx * kNy)) ++expectRank;
    EXPECT_EQ(s[FluidRecord::Ux], double(g)) << "particle " << ownedIndex[n];
    EXPECT_EQ(s[FluidRecord::Porosity], 0.4 + 0.001 * g);
    EXPECT_EQ(s[FluidRecord::CellRank], expectRank + 1.0);
  }

  // The grains in too fine cells and the finest of them, as the serial mapping finds them
  // (cell sizes 0.3-1.2 scattered over the lattice: diameters of 0.2-0.7 fall on both sides)
  std::vector<double> wholeSize(whole.nCells()), slabSize(slab.nCells());
  for (int g = 0; g < whole.nCells(); ++g) wholeSize[g] = 0.3 + 0.009 * ((g * 7919) % 101);
  for (int c = 0; c < slab.nCells(); ++c) slabSize[c] = wholeSize[c + kNx * kNy * k0];
  serial.watchFineCells(wholeSize.data(), 2.0);
  map.watchFineCells(slabSize.data(), 2.0);
  ref.reset(whole.nCells());
  cells.reset(slab.nCells());
  serial.mapParticles(allView, ref, timers);
  map.mapParticles(view, cells, timers);
  if (model != "smooth") EXPECT_GT(serial.fineCellGrains(), 0);
  EXPECT_EQ(map.fineCellGrains(), serial.fineCellGrains());
  const FinestGrain a = serial.finestGrain(), b = map.finestGrain();
  EXPECT_EQ(b.ratio, a.ratio);
  EXPECT_DOUBLE_EQ(b.length / b.diameter, b.ratio);
  if (model == "hat") return;  // its width, 1.5 d, exceeds most of these cells: grains tie at 1.5
  EXPECT_EQ(b.diameter, a.diameter);
  EXPECT_EQ(b.length, a.length);
  EXPECT_EQ(b.at.x, a.at.x);
  EXPECT_EQ(b.at.z, a.at.z);
}

class ParallelExchange : public ::testing::TestWithParam<const char*> {};

TEST_P(ParallelExchange, EachRankGetsTheSerialSharesOfItsCellsAndEachParticleItsCentreCell) {
  expectSerialResults(GetParam(), "auto");
}

TEST_P(ParallelExchange, OnAGeneralMeshToo) {
  if (VoidFractionRegistry::instance().create(GetParam(), "t", test::voidFractionSettings(GetParam()))->needsLattice())
    GTEST_SKIP() << GetParam() << " works on box lattices only";
  expectSerialResults(GetParam(), "general");
}

INSTANTIATE_TEST_SUITE_P(Models, ParallelExchange,
                         ::testing::Values("centre", "divided", "trilinear", "hat", "smooth"));

}  // namespace
}  // namespace soilcfd
