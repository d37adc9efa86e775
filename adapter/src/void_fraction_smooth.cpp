// Smooth kernel on any mesh: a particle's volume goes to the cells whose centres lie
// within R = smoothRadius of its centre, cell c getting
//   share_c = w(r_c) V_c / I,   w(r) = (1 - r^2/R^2)^2,   I = 32 pi R^3 / 105,
// where r_c is the distance of c's centre and I the kernel's integral over space, so that
// the shares of a particle whose kernel lies in the mesh add up to 1 up to the
// discretisation of that integral (on a lattice at most 10 % off at R = 1.5 cells, 3 % at 2,
// 0.6 % at 3: it falls as (h/R)^4). The map divides by their sum over all ranks, which
// keeps the volume exactly, also where a wall cuts the kernel.
//
// Why: w and its slope vanish at R, so every share changes continuously (and smoothly) as
// a particle moves, on any mesh, graded or unstructured: no step in porosity when a grain
// crosses a face. Each cell's share depends only on its own centre and volume, so every
// rank computes its cells' shares alone, the same as in serial.
//
// With no cell centre within R (R below the local cell size), the volume goes to the cell
// holding the particle's centre, as with `centre`. R should be at least the size of the
// cells the particles visit (support of 2R over >= 2 cells); the cost grows as (R/h)^3.
//
// On a box lattice the cells in the kernel come from index arithmetic, elsewhere from the
// locator's bins of cell centres (centre_bins.hpp): work in proportion to the kernel's cells.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/centre_bins.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/settings.hpp"
#include "soilcfd/void_fraction.hpp"

namespace soilcfd {
namespace {

// The fallback's share: any kernel share outweighs it, so after the map's normalisation over
// all ranks the centre cell gets the whole volume only if no rank has a cell centre within R
// (with a share of 1 a rank holding the centre but no centre within R would keep part of a
// volume that in serial goes to another rank's cell).
constexpr double kFallbackShare = 1e-100;

class Smooth final : public VoidFractionModel {
 public:
  explicit Smooth(const Settings& s) : radius_(s.real("smoothRadius")) {
    // parse() has checked a value given; this catches a table made with defaults().
    if (!(radius_ > 0.0))
      throw ConfigError("voidFraction smooth: smoothRadius must be given, > 0 m (the kernel's radius)");
    inverseR2_ = 1.0 / (radius_ * radius_);
    inverseIntegral_ = 105.0 / (32.0 * kPi * radius_ * radius_ * radius_);
  }

  double distribute(Vec3 centre, double, int centreCell, const CellLocator& locator,
                    std::vector<CellShare>& out) const override {
    double given = 0.0;
    if (const StructuredGridLocator* grid = locator.lattice())
      given = onLattice(centre, *grid, out);
    else if (const CentreBins* bins = locator.centreBins(radius_))
      given = onBins(centre, *bins, out);
    else
      throw std::logic_error(std::string("voidFraction smooth: locator '") + locator.name() +
                             "' has neither a lattice nor cell centres and volumes");
    if (given > 0.0 || centreCell < 0) return given;
    out.push_back({centreCell, kFallbackShare});
    return kFallbackShare;
  }

  double reach(double, const CellLocator&) const override { return radius_; }
  // w normalised: integral of w^2 = 1 / (1.975 R^3), so the effective width is 1.2546 R
  double averagingLength(double cellSize, double) const override { return std::max(cellSize, 1.2546 * radius_); }

 private:
  double weight(double d2) const {
    const double q = 1.0 - d2 * inverseR2_;
    return q * q;
  }

  double onBins(Vec3 x, const CentreBins& bins, std::vector<CellShare>& out) const {
    double given = 0.0;
    bins.forEachWithin(x, [&](int cell, double d2, double volume) {
      const double share = weight(d2) * volume * inverseIntegral_;
      out.push_back({cell, share});
      given += share;
    });
    return given;
  }

  // On the whole lattice, keeping this rank's cells: the same shares on every rank. Rows of
  // cells are cut to the kernel's chord, so only cells in the kernel are visited.
  double onLattice(Vec3 x, const StructuredGridLocator& grid, std::vector<CellShare>& out) const {
    if (!grid.inLattice(x)) return 0.0;  // no rank holds the centre: nothing is kept
    const double c[3] = {x.x, x.y, x.z};
    const double h[3] = {grid.spacing(0), grid.spacing(1), grid.spacing(2)};
    const double share = h[0] * h[1] * h[2] * inverseIntegral_;
    const double r2 = radius_ * radius_;
    // Indices of the cells whose centre coordinate along `a` lies within `half` of c[a].
    auto span = [&](int a, double half, int& lo, int& hi) {
      const double f = (c[a] - grid.origin(a)) / h[a] - 0.5, s = half / h[a];
      lo = static_cast<int>(std::max(0.0, std::ceil(f - s)));  // clamped before the cast: any R
      hi = static_cast<int>(std::min(grid.n(a) - 1.0, std::floor(f + s)));
    };
    auto offset = [&](int a, int i) { return grid.origin(a) + (i + 0.5) * h[a] - c[a]; };
    double given = 0.0;
    int k0, k1;
    span(2, radius_, k0, k1);
    for (int k = k0; k <= k1; ++k) {
      const double dz = offset(2, k), restZ = r2 - dz * dz;
      if (restZ <= 0.0) continue;
      int j0, j1;
      span(1, std::sqrt(restZ), j0, j1);
      for (int j = j0; j <= j1; ++j) {
        const double dy = offset(1, j), restY = restZ - dy * dy;
        if (restY <= 0.0) continue;
        int i0, i1;
        span(0, std::sqrt(restY), i0, i1);
        for (int i = i0; i <= i1; ++i) {
          const double dx = offset(0, i), d2 = dx * dx + dy * dy + dz * dz;
          const int cell = grid.cellAt(i, j, k);
          if (d2 >= r2 || cell < 0) continue;
          const double s = weight(d2) * share;
          out.push_back({cell, s});
          given += s;
        }
      }
    }
    return given;
  }

  double radius_, inverseR2_, inverseIntegral_;
};

const Registrar<VoidFractionModel, Smooth> registerSmooth(
    "smooth",
    "kernel (1 - r^2/R^2)^2 over the cells whose centres lie within smoothRadius; continuous in time; any mesh");

}  // namespace
}  // namespace soilcfd
