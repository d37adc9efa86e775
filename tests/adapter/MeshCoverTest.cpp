// Grains outside the mesh: above it (they fall in) against beside or below it.
#include <gtest/gtest.h>

#include "soilcfd/mesh_cover.hpp"

namespace soilcfd {
namespace {

const Box kWater{{0, 0, 0}, {0.042, 0.042, 0.12}};
const Vec3 kDown{0, 0, -9.81};

TEST(MeshCover, AboveTheWaterFallsIn) {
  EXPECT_TRUE(fallsIntoBox({0.021, 0.021, 0.14}, kDown, kWater));
  EXPECT_TRUE(fallsIntoBox({0.0, 0.042, 0.5}, kDown, kWater));  // over an edge
}

TEST(MeshCover, BesideOrBelowDoesNot) {
  EXPECT_FALSE(fallsIntoBox({0.05, 0.021, 0.06}, kDown, kWater));   // beside
  EXPECT_FALSE(fallsIntoBox({0.05, 0.021, 0.14}, kDown, kWater));   // above, but beside
  EXPECT_FALSE(fallsIntoBox({0.021, 0.021, -0.01}, kDown, kWater));  // below
}

TEST(MeshCover, GravityAlongAnotherAxisOrNone) {
  EXPECT_TRUE(fallsIntoBox({0.1, 0.021, 0.06}, {-9.81, 0, 0}, kWater));
  EXPECT_FALSE(fallsIntoBox({0.021, 0.021, 0.14}, {-9.81, 0, 0}, kWater));
  EXPECT_TRUE(fallsIntoBox({0.5, 0.5, 0.5}, {0, 0, 0}, kWater));
}

TEST(MeshCover, SlantedGravity) {
  EXPECT_TRUE(fallsIntoBox({0.06, 0.021, 0.14}, {-1, 0, -1}, kWater));
  EXPECT_FALSE(fallsIntoBox({0.06, 0.021, 0.14}, {1, 0, -1}, kWater));
}

}  // namespace
}  // namespace soilcfd
