// Divided method: the sphere is cut into 32 equal-volume pieces, each represented by a
// point and given to the cell that holds it. The points are the centres of the 4x4x4
// lattice of the bounding cube that fall inside the unit sphere (8 at radius 0.433 and 24
// at 0.829; the volume-median radius of a sphere is 0.794), so the centroid is exact and
// the porosity changes in 32 small steps as a particle crosses a face instead of one.
#include <array>
#include <cmath>

#include "soilcfd/void_fraction.hpp"

namespace soilcfd {
namespace {

std::vector<Vec3> unitSpherePoints() {
  std::vector<Vec3> pts;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const Vec3 p{-0.75 + 0.5 * i, -0.75 + 0.5 * j, -0.75 + 0.5 * k};
        if (dot(p, p) <= 1.0) pts.push_back(p);
      }
  return pts;  // 32 points
}

class Divided final : public VoidFractionModel {
 public:
  double distribute(Vec3 centre, double radius, int centreCell, const CellLocator& locator,
                    std::vector<CellShare>& out) const override {
    static const std::vector<Vec3> points = unitSpherePoints();
    const double each = 1.0 / static_cast<double>(points.size());
    const std::size_t first = out.size();
    double inside = 0.0;
    for (const Vec3& p : points) {
      const int cell = locator.locate(centre + radius * p, centreCell);
      if (cell < 0) continue;
      inside += each;
      bool merged = false;
      for (std::size_t k = first; k < out.size(); ++k)
        if (out[k].cell == cell) { out[k].share += each; merged = true; break; }
      if (!merged) out.push_back({cell, each});
    }
    return inside;
  }
};

const Registrar<VoidFractionModel, Divided> registerDivided(
    "divided", "volume cut into 32 equal pieces located separately");

}  // namespace
}  // namespace soilcfd
