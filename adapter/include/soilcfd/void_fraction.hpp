#pragma once
// Void-fraction models: how a particle's volume is shared among cells.
//
// A model lists (cell, share) pairs for one particle; the shares of the particle's
// in-mesh part add up to `insideShare` (1 when the whole particle is inside). The caller
// divides by insideShare, summed over the ranks, so that the volume of a particle whose
// centre is in the fluid is conserved exactly, also when part of it pokes through a wall or
// another rank's patch:
//   sum over cells of mapped volume = sum of V_p over particles whose centre is in the mesh.
// Only the shares' proportions reach the cells, then: smooth's add up to about 1 (a
// quadrature of its kernel), and its fallback is one tiny share (void_fraction_smooth.cpp).
//
// The models are registered by name (couplingProperties: voidFraction): centre, divided
// (void_fraction_centre.cpp, _divided.cpp), trilinear (_trilinear.cpp), overlap and hat
// (_kernel.cpp), smooth (_smooth.cpp). One with coefficients reads them from
// couplingProperties' settings, where they are declared (settings_case.cpp).
#include <memory>
#include <vector>

#include "soilcfd/locate.hpp"
#include "soilcfd/registry.hpp"

namespace soilcfd {

struct CellShare {
  int cell;
  double share;  // fraction of the particle's volume given to `cell`
};

class VoidFractionModel {
 public:
  virtual ~VoidFractionModel() = default;
  // Appends the shares of a particle at `centre` with `radius`, whose centre lies in
  // `centreCell` (-1 if not in this mesh, or in another rank's cells); returns the sum of
  // the shares appended. In parallel each rank appends its own cells' shares; their sum
  // over ranks is the particle's in-mesh part.
  virtual double distribute(Vec3 centre, double radius, int centreCell, const CellLocator& locator,
                            std::vector<CellShare>& out) const = 0;
  // True if the model needs a box-lattice mesh (CellLocator::lattice() not null).
  virtual bool needsLattice() const { return false; }
  // How far from the centre the shares of a particle of `radius` can reach [m]: the
  // parallel exchange sends a particle to every rank whose cells lie that close.
  virtual double reach(double radius, const CellLocator&) const { return radius; }
  // The length over which the porosity averages a particle of `radius` [m] in a cell of
  // `cellSize` (the cube root of its volume): the cell itself, or a kernel's effective
  // width where that is larger, the cube root of 1 / integral of w^2 for the kernel w
  // normalised to 1 (the volume of the box that averages as evenly).
  virtual double averagingLength(double cellSize, double /*radius*/) const { return cellSize; }
};

using VoidFractionRegistry = ModelRegistry<VoidFractionModel>;
extern template class Registry<std::unique_ptr<VoidFractionModel>, const Settings&>;  // registries.cpp

}  // namespace soilcfd
