#pragma once
// Finds a cell whose porosity goes back and forth between the same two values, coupling
// step after coupling step: a limit cycle between a grain and the pore pressure its
// porosity changes drive. A grain at rest on a cell face moves a piece of its volume across
// the face and back (with the `divided` void fraction, a whole layer of its sub-volumes at
// once); the jump drives a pressure pulse through the continuity source dn/dt that pushes
// the grain back across (docs/validation/sandpile.md, the tank at rest). A grain that
// really moves, settles or leaves changes its cells' porosity in steps that do not undo
// each other exactly, so an exact undoing many times running is the cycle's mark.
#include <vector>

namespace soilcfd {

class PorosityFlicker {
 public:
  // A change that undoes the cell's last change to this relative tolerance counts as a
  // reversal; `runs` reversals in a row mark the cell.
  explicit PorosityFlicker(int runs = 8, double tolerance = 1e-6) : runs_(runs), tolerance_(tolerance) {}

  // A new mapping of `cells` cells begins (the state is kept while the count is the same).
  void begin(int cells);
  // The cell's porosity went from `before` to `after` in this mapping.
  void observe(int cell, double before, double after);

  // Of this mapping's marked cells, the one with the largest jump: its index (-1: none) and
  // the jump.
  int worstCell() const { return worstCell_; }
  double worstJump() const { return worstJump_; }

 private:
  int runs_;
  double tolerance_;
  std::vector<double> lastChange_;  // the cell's last non-zero change, signed
  std::vector<int> reversals_;      // consecutive non-zero changes that undid the one before
  int worstCell_ = -1;
  double worstJump_ = 0.0;
};

}  // namespace soilcfd
