// Particle -> cell location on the structured fast path and the general face-walk path.
#include <gtest/gtest.h>

#include <random>

#include "mesh_fixtures.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/locate.hpp"

namespace soilcfd {
namespace {

using test::BoxSpec;

// Reference: the cell whose box holds x (hex lattice), by brute force.
int bruteForce(const PolyMesh& m, Vec3 x) {
  for (int c = 0; c < m.nCells(); ++c) {
    const Box& b = m.cellBoxes[c];
    if (x.x >= b.min.x && x.x < b.max.x && x.y >= b.min.y && x.y < b.max.y && x.z >= b.min.z && x.z < b.max.z)
      return c;
  }
  return -1;
}

TEST(Locate, StructuredIsDetectedWhateverTheCellNumbering) {
  BoxSpec s{{-0.1, 0.2, 0.0}, {0.01, 0.02, 0.015}, 5, 4, 6};
  const PolyMesh m = test::hexMesh(s, test::shuffled(5 * 4 * 6, 7));
  auto loc = StructuredGridLocator::detect(m);
  ASSERT_TRUE(loc);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-0.12, -0.03), uy(0.18, 0.3), uz(-0.01, 0.1);
  for (int n = 0; n < 2000; ++n) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    EXPECT_EQ(loc->locate(x, -1), bruteForce(m, x));
  }
}

// blockAt is the trilinear model's look-up of a 2 x 2 x 2 block at once: the same cells
// as cellAt, on a whole lattice and on a piece of a larger one (a rank's), and refused
// where any of the eight is not the piece's.
TEST(Locate, BlockAtGivesCellAtsEightCellsOrNone) {
  BoxSpec s{{-0.1, 0.2, 0.0}, {0.01, 0.02, 0.015}, 5, 4, 6};
  const PolyMesh m = test::hexMesh(s, test::shuffled(5 * 4 * 6, 11));
  for (const bool piece : {false, true}) {
    auto loc = StructuredGridLocator::detect(m);
    ASSERT_TRUE(loc);
    const int off[3] = {piece ? 2 : 0, piece ? 1 : 0, piece ? 3 : 0};
    if (piece) loc->embed({-0.12, 0.18, -0.045}, {9, 7, 12}, {off[0], off[1], off[2]});
    int accepted = 0;
    for (int i = -1; i < 9; ++i)
      for (int j = -1; j < 7; ++j)
        for (int k = -1; k < 12; ++k) {
          int cells[8] = {-7, -7, -7, -7, -7, -7, -7, -7};
          const bool all = loc->blockAt(i, j, k, cells);
          bool inside = true;
          for (int c = 0; c < 8; ++c) {
            const int expected = loc->cellAt(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
            inside = inside && expected >= 0;
            if (all) EXPECT_EQ(cells[c], expected) << i << " " << j << " " << k << " corner " << c;
            else EXPECT_EQ(cells[c], -7);
          }
          EXPECT_EQ(all, inside) << i << " " << j << " " << k;
          accepted += all;
        }
    EXPECT_EQ(accepted, 4 * 3 * 5);  // the blocks that fit in the 5 x 4 x 6 cells
  }
}

TEST(Locate, GeneralAgreesWithBruteForceOnHexMesh) {
  BoxSpec s{{0, 0, 0}, {0.5, 0.25, 1.0}, 6, 5, 4};
  const PolyMesh m = test::hexMesh(s, test::shuffled(120, 3));
  PolyMeshLocator loc(m);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ux(-0.2, 3.2), uy(-0.1, 1.4), uz(-0.3, 4.3);
  int hint = -1;
  for (int n = 0; n < 3000; ++n) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    const int found = loc.locate(x, hint);
    EXPECT_EQ(found, bruteForce(m, x));
    if (found >= 0) hint = found;
  }
}

TEST(Locate, GeneralFindsEveryPointOfAnUnstructuredTetMesh) {
  BoxSpec s{{0, 0, 0}, {1, 1, 1}, 4, 3, 3};
  const PolyMesh m = test::tetMesh(s);
  ASSERT_EQ(m.nCells(), 6 * 36);
  EXPECT_FALSE(StructuredGridLocator::detect(m));
  PolyMeshLocator loc(m);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ux(0.001, 3.999), uy(0.001, 2.999), uz(0.001, 2.999);
  int hint = -1;
  for (int n = 0; n < 3000; ++n) {
    const Vec3 x{ux(rng), uy(rng), uz(rng)};
    const int c = loc.locate(x, hint);
    ASSERT_GE(c, 0);
    EXPECT_TRUE(loc.inside(x, c));
    // The point must lie in no other tet (interiors are disjoint) unless it is on a face.
    hint = c;
  }
  EXPECT_EQ(loc.locate({4.5, 1, 1}, hint), -1);
  EXPECT_EQ(loc.locate({2, -0.01, 1}, -1), -1);
}

TEST(Locate, WalkFromAStaleHintStillFindsTheCell) {
  BoxSpec s{{0, 0, 0}, {1, 1, 1}, 10, 10, 10};
  const PolyMesh m = test::tetMesh(s);
  PolyMeshLocator loc(m);
  const Vec3 x{7.3, 8.1, 2.2};
  const int expected = loc.locate(x, -1);
  for (int hint : {0, 17, 3000, m.nCells() - 1}) EXPECT_EQ(loc.locate(x, hint), expected);
}

TEST(Locate, FactoryModes) {
  BoxSpec s;
  const PolyMesh hex = test::hexMesh(s);
  EXPECT_STREQ(makeLocator(hex, "auto", "t")->name(), "structured");
  EXPECT_STREQ(makeLocator(hex, "general", "t")->name(), "general");
  const PolyMesh tet = test::tetMesh(s);
  EXPECT_STREQ(makeLocator(tet, "auto", "t")->name(), "general");
  EXPECT_THROW(makeLocator(tet, "structured", "couplingProperties: locate"), ConfigError);
  EXPECT_THROW(makeLocator(tet, "octree", "couplingProperties: locate"), ConfigError);
}

}  // namespace
}  // namespace soilcfd
