// Volume conservation of the void-fraction models, also for particles straddling cells
// and poking out of the mesh, on a hex lattice and on a tetrahedral mesh.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "map_particles.hpp"
#include "mesh_fixtures.hpp"
#include "model_settings.hpp"
#include "soilcfd/buoyancy.hpp"
#include "soilcfd/coupling_map.hpp"
#include "soilcfd/void_fraction.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {
namespace {

// Maps `n` random particles through CouplingMap and returns (sum mapped, sum of V_p of
// particles whose centre is in the mesh).
std::pair<double, double> mapRandomParticles(const PolyMesh& mesh, const CellLocator& loc,
                                             const std::string& model, Box region, int n) {
  auto vf = VoidFractionRegistry::instance().create(model, "test", test::voidFractionSettings(model));
  return test::mapRandomParticles(mesh, loc, *vf, region, n, 0.05, 0.45, 11);
}

class VoidFraction : public ::testing::TestWithParam<std::string> {};

TEST_P(VoidFraction, ConservesVolumeOnHexLatticeIncludingStraddlersAndWallPokers) {
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 6, 5, 4};
  const PolyMesh mesh = test::hexMesh(s, test::shuffled(120, 5));
  auto loc = makeLocator(mesh, "auto", "t");
  // Region larger than the mesh: some particles are outside, some straddle the boundary.
  const auto [mapped, expected] = mapRandomParticles(mesh, *loc, GetParam(), {{-0.5, -0.5, -0.5}, {6.5, 5.5, 4.5}}, 500);
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(mapped, expected, 1e-12 * expected);
}

TEST_P(VoidFraction, ConservesVolumeOnTetMesh) {
  if (VoidFractionRegistry::instance().create(GetParam(), "t", test::voidFractionSettings(GetParam()))->needsLattice())
    GTEST_SKIP() << GetParam() << " works on box lattices only";
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 3, 3, 3};
  const PolyMesh mesh = test::tetMesh(s);
  PolyMeshLocator loc(mesh);
  const auto [mapped, expected] = mapRandomParticles(mesh, loc, GetParam(), {{-0.3, -0.3, -0.3}, {3.3, 3.3, 3.3}}, 300);
  ASSERT_GT(expected, 0.0);
  EXPECT_NEAR(mapped, expected, 1e-12 * expected);
}

INSTANTIATE_TEST_SUITE_P(Models, VoidFraction,
                         ::testing::Values("centre", "divided", "trilinear", "overlap", "hat", "smooth"));

TEST(Trilinear, PorosityFollowsACompressingChainContinuously) {
  // A chain of spheres of spacing s along z in a column of cells of height h = 5 s: each
  // cell holds exactly 5 particle volumes whatever the offset; compressing the chain by a
  // small strain raises the solid volume in the cells it still covers, with no jump.
  test::BoxSpec s{{0, 0, 0}, {1, 1, 5}, 1, 1, 10};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  auto vf = VoidFractionRegistry::instance().create("trilinear", "t", couplingPropertiesSettings().defaults());
  ASSERT_TRUE(vf->needsLattice());
  auto cellLoad = [&](double strain, double offset) {
    std::vector<double> load(mesh.nCells(), 0.0);
    std::vector<CellShare> out;
    for (int i = 0; i < 50; ++i) {
      const Vec3 x{0.5, 0.5, (offset + i) * (1 - strain)};
      out.clear();
      vf->distribute(x, 0.5, loc->locate(x, -1), *loc, out);
      for (const auto& c : out) load[c.cell] += c.share;
    }
    return load;
  };
  for (double offset : {0.5, 0.13, 0.77}) {
    const auto l = cellLoad(0.0, offset);
    for (int c = 1; c < 9; ++c) EXPECT_NEAR(l[c], 5.0, 1e-12) << "offset " << offset << " cell " << c;
  }
  // Strain 1e-3: cells well inside the chain gain 5e-3 particle volumes, smoothly.
  const auto a = cellLoad(0.0, 0.5), b = cellLoad(1e-3, 0.5);
  EXPECT_NEAR(b[3] - a[3], 5.0 * 1e-3 / (1 - 1e-3), 2e-4);
}

TEST(Overlap, IsTheExactSphereSlabVolumeInAColumn) {
  // A sphere of radius 0.5 centred 0.2 below a face of a one-cell-wide column: the part
  // above the face is a spherical cap of height 0.3, V = pi h^2 (3r - h)/3.
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 1, 1, 4};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  auto vf = VoidFractionRegistry::instance().create("overlap", "t", couplingPropertiesSettings().defaults());
  std::vector<CellShare> out;
  const Vec3 x{0.5, 0.5, 1.8};
  vf->distribute(x, 0.5, loc->locate(x, -1), *loc, out);
  ASSERT_EQ(out.size(), 2u);
  const double cap = M_PI * 0.09 * (1.5 - 0.3) / 3.0, sphere = M_PI / 6.0;
  EXPECT_NEAR(out[1].share, cap / sphere, 1e-14);
  EXPECT_NEAR(out[0].share + out[1].share, 1.0, 1e-14);
}

TEST(Trilinear, RefusesGeneralMeshes) {
  test::BoxSpec s;
  const PolyMesh tet = test::tetMesh(s);
  PolyMeshLocator loc(tet);
  EXPECT_EQ(loc.lattice(), nullptr);
}

TEST(Divided, StraddlingParticleIsSharedSymmetrically) {
  // A sphere centred on the face between two cells gives each half of its volume.
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 2, 1, 1};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  auto vf = VoidFractionRegistry::instance().create("divided", "t", couplingPropertiesSettings().defaults());
  std::vector<CellShare> out;
  const double inside = vf->distribute({1.0, 0.5, 0.5}, 0.3, 1, *loc, out);
  EXPECT_DOUBLE_EQ(inside, 1.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].share, 0.5);
  EXPECT_DOUBLE_EQ(out[1].share, 0.5);
}

// The models' coefficients are couplingProperties keywords, read by the model itself.
Settings caseSettings(std::vector<std::pair<std::string, std::string>> given) {
  given.push_back({"demScript", "in.test"});
  return couplingPropertiesSettings().parse(given, "constant/couplingProperties");
}

TEST(Hat, HalfWidthIsHatWidthDiameters) {
  // A sphere of radius 0.5 centred 0.2 below a face of a one-cell-wide column: the tent of
  // half-width w puts (1 - 0.2/w)^2/2 above the face.
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 1, 1, 4};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  for (const auto& [width, w] : {std::pair<const char*, double>{"1", 1.0}, {"0.5", 0.5}, {"2", 2.0}}) {
    auto vf = VoidFractionRegistry::instance().create("hat", "t",
                                                      caseSettings({{"voidFraction", "hat"}, {"hatWidth", width}}));
    EXPECT_DOUBLE_EQ(vf->reach(0.5, *loc), w) << width;
    std::vector<CellShare> out;
    const Vec3 x{0.5, 0.5, 1.8};
    double total = vf->distribute(x, 0.5, loc->locate(x, -1), *loc, out);
    EXPECT_NEAR(total, 1.0, 1e-14) << width;
    double above = 0.0;
    for (const CellShare& c : out)
      if (mesh.cellCentres[c.cell].z > 2.0) above += c.share;
    EXPECT_NEAR(above, 0.5 * (1 - 0.2 / w) * (1 - 0.2 / w), 1e-14) << width;
  }
}

TEST(Divided, PiecesComeFromALatticeOfDividedLatticePointsPerAxis) {
  // A sphere of radius 1 centred 0.4 before the face x = 2: with 4 points per axis the 4
  // pieces at x offset +0.75 are beyond it (4 of 32), with 2 the 4 at +0.5 (4 of 8).
  test::BoxSpec s{{0, 0, 0}, {1, 4, 4}, 3, 1, 1};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  for (const auto& [n, beyond] : {std::pair<const char*, double>{"4", 4.0 / 32}, {"2", 0.5}}) {
    auto vf = VoidFractionRegistry::instance().create(
        "divided", "t", caseSettings({{"voidFraction", "divided"}, {"dividedLattice", n}}));
    std::vector<CellShare> out;
    const Vec3 x{1.6, 2.0, 2.0};
    EXPECT_DOUBLE_EQ(vf->distribute(x, 1.0, loc->locate(x, -1), *loc, out), 1.0) << n;
    double second = 0.0;
    for (const CellShare& c : out)
      if (mesh.cellCentres[c.cell].x > 2.0) second += c.share;
    EXPECT_DOUBLE_EQ(second, beyond) << n;
  }
}

TEST(VoidFractionRegistry, ACoefficientOfAModelNotChosenIsAnError) {
  try {
    caseSettings({{"hatWidth", "2"}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "constant/couplingProperties: hatWidth is a coefficient of voidFraction hat, and voidFraction is "
                 "centre: remove hatWidth or choose voidFraction hat");
  }
}

TEST(CouplingMap, MomentumGivenToCellsEqualsMeanDragOnParticlesAndFluidIsSampled) {
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 4, 4, 4};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  auto vf = VoidFractionRegistry::instance().create("divided", "t", couplingPropertiesSettings().defaults());
  const int n = 50, steps = 7;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.2, 4.2), f(-1, 1);
  std::vector<double> x(3 * n), v(3 * n, 0.0), r(n, 0.2), drag(DragRecord::size * n), fluid(FluidRecord::size * n, 0.0);
  Vec3 expected{};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) x[3 * i + k] = u(rng);
    for (int k : {DragRecord::Fx, DragRecord::Fy, DragRecord::Fz, DragRecord::Beta})
      drag[DragRecord::size * i + k] = steps * std::abs(f(rng));
    if (loc->locate(load3(&x[3 * i]), -1) >= 0)
      expected = expected + (1.0 / steps) * load3(&drag[DragRecord::size * i + DragRecord::Fx]);
  }
  LocalParticles p;
  p.count = n; p.x = x.data(); p.v = v.data(); p.radius = r.data(); p.drag = drag.data();
  p.fluid = fluid.data(); p.stepsAccumulated = steps;
  CouplingMap map(*loc, *vf, MPI_COMM_SELF);
  CellExchange cells;
  cells.reset(mesh.nCells());
  Timers timers;
  map.mapParticles(p, cells, timers);
  Vec3 total{};
  for (const Vec3& c : cells.force) total = total + c;
  EXPECT_NEAR(total.x, expected.x, 1e-12);
  EXPECT_NEAR(total.y, expected.y, 1e-12);
  EXPECT_NEAR(total.z, expected.z, 1e-12);

  // Sampling returns the values of the cell holding each centre, and 0 = "not in fluid".
  std::vector<double> U(3 * mesh.nCells()), por(mesh.nCells());
  for (int c = 0; c < mesh.nCells(); ++c) {
    U[3 * c] = c; U[3 * c + 1] = -c; U[3 * c + 2] = 2.0 * c; por[c] = 0.5 + 0.001 * c;
  }
  map.sampleFluid({U.data(), por.data(), nullptr}, p, timers);
  for (int i = 0; i < n; ++i) {
    const double* s2 = &fluid[FluidRecord::size * i];
    const int c = loc->locate(load3(&x[3 * i]), -1);
    if (c < 0) { EXPECT_EQ(s2[FluidRecord::Cell], 0.0); continue; }
    EXPECT_EQ(s2[FluidRecord::Cell], c + 1);
    EXPECT_EQ(s2[FluidRecord::Uz], 2.0 * c);
    EXPECT_EQ(s2[FluidRecord::Porosity], por[c]);
  }
}

// The grains in cells too small to average them: counted in the mapping against each
// cell's own size (or a kernel's effective width where larger), the finest named; a grain
// outside the mesh (here one whose diameter is twice the cells') is no grain in the fluid.
TEST(CouplingMap, FineCellsCountsGrainsBelowTheLimitAndNamesTheFinest) {
  test::BoxSpec s{{0, 0, 0}, {1, 1, 1}, 4, 4, 4};
  const PolyMesh mesh = test::hexMesh(s);
  auto loc = makeLocator(mesh, "auto", "t");
  std::vector<double> x = {0.5, 0.5, 0.5,  2.5, 2.5, 2.5,  3.5, 3.5, 3.5,  9.0, 9.0, 9.0};
  std::vector<double> r = {0.2, 0.3, 0.2, 1.0};
  const int n = 4;
  std::vector<double> v(3 * n, 0.0), drag(DragRecord::size * n, 0.0), fluid(FluidRecord::size * n, 0.0);
  LocalParticles p;
  p.count = n; p.x = x.data(); p.v = v.data(); p.radius = r.data(); p.drag = drag.data();
  p.fluid = fluid.data(); p.stepsAccumulated = 1;
  std::vector<double> size(mesh.nCells(), 1.0);
  size[loc->locate({3.5, 3.5, 3.5}, -1)] = 0.5;  // the third grain's cell
  for (const char* model : {"centre", "smooth", "hat"}) {
    auto vf = VoidFractionRegistry::instance().create(model, "t", test::voidFractionSettings(model, "3"));
    CouplingMap map(*loc, *vf, MPI_COMM_SELF);
    CellExchange cells;
    cells.reset(mesh.nCells());
    Timers timers;
    map.mapParticles(p, cells, timers);
    EXPECT_EQ(map.fineCellGrains(), 0) << model << ": not watched";
    map.watchFineCells(size.data(), 2.0);
    map.mapParticles(p, cells, timers);
    const FinestGrain finest = map.finestGrain();
    const std::string m = model;
    if (m == "centre") {  // lengths / diameters 2.5, 1.67, 1.25
      EXPECT_EQ(map.fineCellGrains(), 2);
      EXPECT_DOUBLE_EQ(finest.ratio, 1.25);
      EXPECT_DOUBLE_EQ(finest.at.z, 3.5);
      EXPECT_DOUBLE_EQ(finest.diameter, 0.4);
      EXPECT_DOUBLE_EQ(finest.length, 0.5);
    } else if (m == "smooth") {  // the kernel's effective width 1.2546 x 3: 9.41, 6.27, 9.41
      EXPECT_EQ(map.fineCellGrains(), 0);
      EXPECT_NEAR(finest.ratio, 1.2546 * 3 / 0.6, 1e-12);
      EXPECT_NEAR(finest.length, 1.2546 * 3, 1e-12);
    } else {  // hat, hatWidth 1: 1.5 d wide, so max(cell, 1.5 d) / d = 2.5, 1.67, 1.5
      EXPECT_EQ(map.fineCellGrains(), 2);
      EXPECT_DOUBLE_EQ(finest.ratio, 1.5);
      EXPECT_DOUBLE_EQ(finest.length, 0.6);
    }
    map.watchFineCells(nullptr, 0.0);
    map.mapParticles(p, cells, timers);
    EXPECT_EQ(map.fineCellGrains(), 0) << model << ": watch stopped";
  }
}

}  // namespace
}  // namespace soilcfd
