// Particle centroid method: the whole volume goes to the cell holding the centre.
// Cheapest; steps in porosity as particles cross faces, so cells should be >= 3-5 d.
#include "soilcfd/void_fraction.hpp"

namespace soilcfd {
namespace {

class Centre final : public VoidFractionModel {
 public:
  double distribute(Vec3, double, int centreCell, const CellLocator&,
                    std::vector<CellShare>& out) const override {
    if (centreCell < 0) return 0.0;
    out.push_back({centreCell, 1.0});
    return 1.0;
  }
  double reach(double, const CellLocator&) const override { return 0.0; }
};

const Registrar<VoidFractionModel, Centre> registerCentre(
    "centre", "whole particle volume in the cell of its centre");

}  // namespace
}  // namespace soilcfd
