// Product-kernel methods on box lattices: the particle's volume is split among cells by a
// one-dimensional volume distribution along each axis, multiplied:
//   share(i, j, k) = Fx(i) Fy(j) Fz(k),  F(cell) = G(s_hi) - G(s_lo),  s = coordinate - centre,
// where G is the kernel's cumulative distribution (0 below its support, 1 above). The
// volume is kept exactly (each F sums to 1; parts beyond the mesh go to the boundary cell)
// and the shares move continuously with the particle, so dn/dt follows a compacting
// skeleton (consolidation). Two kernels:
//   overlap: G = (2 + 3t - t^3)/4, t = s/r: the sphere's own slab volumes. Exact in a
//            one-cell-wide column, sharp at a packing's top, but it keeps the sphere's
//            structure: a face through a sphere's centre sees 1.5x the mean solid area, one
//            through a contact sees none, so dn/dt of a cell depends on where its faces cut
//            the spheres.
//   hat:     a tent of half-width w = hatWidth x d (one diameter by default):
//            G = (1 + s/w)^2/2 below the centre, 1 - (1 - s/w)^2/2 above. Copies of it
//            spaced w apart add up to a constant, so with w = d a chain or a packing is
//            represented without sub-particle ripple; the surface of a packing is smeared
//            over w.
#include <algorithm>
#include <array>
#include <cmath>

#include "soilcfd/settings.hpp"
#include "soilcfd/void_fraction.hpp"

namespace soilcfd {
namespace {

// A kernel's cumulative distribution G(s) for a particle of `radius`, whose support is
// [-w, w] with w = supportInRadii x radius. Its effective width is 1 / integral of g^2 for
// its density g = G' (the width of the box that averages as evenly), in units of w; 0
// leaves the averaging to the cell (VoidFractionModel::averagingLength).
struct Kernel {
  double (*cumulative)(double s, double radius, double supportInRadii);
  double supportInRadii;  // half-width of the support in particle radii
  double effectiveWidth;  // in units of the support's half-width
  double operator()(double s, double radius) const { return cumulative(s, radius, supportInRadii); }
};

// The sphere's own slab volumes: its support is the sphere (supportInRadii 1).
double sphereSlab(double s, double r, double) {
  const double t = std::clamp(s / r, -1.0, 1.0);
  return 0.25 * (2.0 + 3.0 * t - t * t * t);
}

double tent(double s, double r, double supportInRadii) {
  const double u = std::clamp(s / (supportInRadii * r), -1.0, 1.0);
  return u < 0 ? 0.5 * (1 + u) * (1 + u) : 1 - 0.5 * (1 - u) * (1 - u);
}

constexpr int kMaxCellsPerAxis = 64;

// Fractions along one axis: cells first.. first+count-1.
int axisFractions(const Kernel& k, double c, double r, const StructuredGridLocator& grid, int axis,
                  int& first, std::array<double, kMaxCellsPerAxis>& f) {
  const double o = grid.origin(axis), h = grid.spacing(axis);
  const int n = grid.n(axis);
  const double w = k.supportInRadii * r;
  int lo = std::clamp(static_cast<int>(std::floor((c - w - o) / h)), 0, n - 1);
  int hi = std::clamp(static_cast<int>(std::floor((c + w - o) / h)), 0, n - 1);
  hi = std::min(hi, lo + kMaxCellsPerAxis - 1);
  first = lo;
  for (int i = lo; i <= hi; ++i) {
    const double a = (i == lo) ? 0.0 : k(o + i * h - c, r);        // below the mesh: into lo
    const double b = (i == hi) ? 1.0 : k(o + (i + 1) * h - c, r);  // above: into hi
    f[i - lo] = b - a;
  }
  return hi - lo + 1;
}

class ProductKernel : public VoidFractionModel {
 public:
  explicit ProductKernel(Kernel kernel) : kernel_(kernel) {}
  bool needsLattice() const override { return true; }

  double distribute(Vec3 centre, double radius, int, const CellLocator& locator,
                    std::vector<CellShare>& out) const override {
    const StructuredGridLocator* grid = locator.lattice();
    // Every rank holding a piece of the support computes the whole particle's shares on the
    // whole lattice and keeps its own cells', so the pieces add up to 1 across ranks.
    if (!grid || !grid->inLattice(centre)) return 0.0;
    const double c[3] = {centre.x, centre.y, centre.z};
    std::array<std::array<double, kMaxCellsPerAxis>, 3> f;
    int first[3], count[3];
    double given = 0.0;
    for (int a = 0; a < 3; ++a) count[a] = axisFractions(kernel_, c[a], radius, *grid, a, first[a], f[a]);
    for (int k = 0; k < count[2]; ++k)
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i) {
          const double share = f[0][i] * f[1][j] * f[2][k];
          const int cell = grid->cellAt(first[0] + i, first[1] + j, first[2] + k);
          if (share > 0.0 && cell >= 0) {
            out.push_back({cell, share});
            given += share;
          }
        }
    return given;
  }

  double reach(double radius, const CellLocator&) const override { return kernel_.supportInRadii * radius; }
  double averagingLength(double cellSize, double radius) const override {
    return std::max(cellSize, kernel_.effectiveWidth * kernel_.supportInRadii * radius);
  }

 private:
  const Kernel kernel_;
};

class Overlap final : public ProductKernel {
 public:
  Overlap() : ProductKernel({&sphereSlab, 1.0, 0.0}) {}  // the sphere's slabs: the cell averages
};

// hatWidth is in diameters, the support in radii. A tent of half-width w: the integral of
// its density's square is 2 / (3 w), so its effective width is 1.5 w.
class Hat final : public ProductKernel {
 public:
  explicit Hat(const Settings& s) : ProductKernel({&tent, 2.0 * s.real("hatWidth"), 1.5}) {}
};

const Registrar<VoidFractionModel, Overlap> registerOverlap(
    "overlap", "the sphere's exact slab volumes along each axis, multiplied; continuous; box lattice only");
const Registrar<VoidFractionModel, Hat> registerHat(
    "hat",
    "tent kernel of half-width hatWidth diameters along each axis; continuous, no sub-particle ripple; box lattice only");

}  // namespace
}  // namespace soilcfd
