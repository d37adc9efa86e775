// Trilinear method (CFDEM's "trilinear"): the particle's volume goes to the 8 cell centres
// around it with trilinear (hat-function) weights, clamped at the mesh boundary.
//
// Why: the porosity then moves continuously with the particles. A column that compresses
// by a fraction of a particle diameter changes no cell's particle count, so with the centre
// or divided methods dn/dt = 0 and no pore water is expelled; with trilinear weights the
// porosity follows the compaction (a uniform chain of spacing s gives exactly h/s particles
// per cell for any offset when s divides the cell size h), which consolidation needs.
// Needs a uniform box lattice of cells.
#include <cmath>

#include "soilcfd/void_fraction.hpp"

namespace soilcfd {
namespace {

class Trilinear final : public VoidFractionModel {
 public:
  bool needsLattice() const override { return true; }

  double distribute(Vec3 centre, double, int, const CellLocator& locator,
                    std::vector<CellShare>& out) const override {
    const StructuredGridLocator* grid = locator.lattice();
    // On the whole lattice, keeping this rank's cells: pieces add up to 1 across ranks.
    if (!grid || !grid->inLattice(centre)) return 0.0;
    const double x[3] = {centre.x, centre.y, centre.z};
    int lo[3], hi[3];
    double w[3];
    for (int a = 0; a < 3; ++a) {
      const double f = (x[a] - grid->origin(a)) / grid->spacing(a) - 0.5;  // in cell-centre units
      const int i = static_cast<int>(std::floor(f));
      w[a] = f - i;
      lo[a] = i < 0 ? 0 : (i >= grid->n(a) ? grid->n(a) - 1 : i);
      hi[a] = i + 1 >= grid->n(a) ? grid->n(a) - 1 : (i + 1 < 0 ? 0 : i + 1);
    }
    const std::size_t first = out.size();
    double given = 0.0;
    for (int c = 0; c < 8; ++c) {
      const int ii = (c & 1) ? hi[0] : lo[0], jj = (c & 2) ? hi[1] : lo[1], kk = (c & 4) ? hi[2] : lo[2];
      const double share = ((c & 1) ? w[0] : 1 - w[0]) * ((c & 2) ? w[1] : 1 - w[1]) * ((c & 4) ? w[2] : 1 - w[2]);
      const int cell = grid->cellAt(ii, jj, kk);
      if (share <= 0.0 || cell < 0) continue;
      given += share;
      bool merged = false;
      for (std::size_t k = first; k < out.size(); ++k)
        if (out[k].cell == cell) { out[k].share += share; merged = true; break; }
      if (!merged) out.push_back({cell, share});
    }
    return given;
  }

  // Shares go to cells whose centres are within one cell of the particle's centre.
  double reach(double, const CellLocator& locator) const override {
    const StructuredGridLocator* grid = locator.lattice();
    return grid ? std::fmax(grid->spacing(0), std::fmax(grid->spacing(1), grid->spacing(2))) : 0.0;
  }
};

const Registrar<VoidFractionModel, Trilinear> registerTrilinear(
    "trilinear", "hat-function weights to the 8 nearest cell centres; continuous in time; box lattice only");

}  // namespace
}  // namespace soilcfd
