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
    if (!grid) return 0.0;
    const double x[3] = {centre.x, centre.y, centre.z};
    int index[3][2];      // per axis: the lattice index of the cell centre below and above x
    double weight[3][2];  // and their hat-function weights
    bool clamped = false;
    for (int a = 0; a < 3; ++a) {
      const double cells = (x[a] - grid->origin(a)) / grid->spacing(a);
      // On the whole lattice (StructuredGridLocator::inLattice), keeping this rank's
      // cells: the pieces add up to 1 across ranks.
      if (!(cells >= 0.0 && cells < grid->n(a))) return 0.0;
      const double f = cells - 0.5;  // in cell-centre units
      const int i = static_cast<int>(std::floor(f));
      const double w = f - i;
      const int last = grid->n(a) - 1;
      index[a][0] = i < 0 ? 0 : (i > last ? last : i);
      index[a][1] = i + 1 > last ? last : (i + 1 < 0 ? 0 : i + 1);
      weight[a][0] = 1 - w;
      weight[a][1] = w;
      clamped = clamped || index[a][0] == index[a][1];
    }
    CellShare found[8];
    int count = 0;
    double given = 0.0;
    int block[8];
    if (!clamped && grid->blockAt(index[0][0], index[1][0], index[2][0], block)) {
      // All eight cells distinct and this rank's: the common case, without look-ups per cell
      for (int c = 0; c < 8; ++c) {
        const double share = weight[0][c & 1] * weight[1][(c >> 1) & 1] * weight[2][c >> 2];
        if (share <= 0.0) continue;
        given += share;
        found[count].cell = block[c];
        found[count].share = share;
        ++count;
      }
      out.insert(out.end(), found, found + count);
      return given;
    }
    // Clamped at the lattice's boundary (cells repeat: their shares merge) or at another
    // rank's piece (its cells are skipped)
    for (int c = 0; c < 8; ++c) {
      const int bx = c & 1, by = (c >> 1) & 1, bz = c >> 2;
      const double share = weight[0][bx] * weight[1][by] * weight[2][bz];
      const int cell = grid->cellAt(index[0][bx], index[1][by], index[2][bz]);
      if (share <= 0.0 || cell < 0) continue;
      given += share;
      bool merged = false;
      for (int k = 0; k < count; ++k)
        if (found[k].cell == cell) { found[k].share += share; merged = true; break; }
      if (!merged) {
        found[count].cell = cell;
        found[count].share = share;
        ++count;
      }
    }
    out.insert(out.end(), found, found + count);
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
