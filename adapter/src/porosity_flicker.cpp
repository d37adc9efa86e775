#include "soilcfd/porosity_flicker.hpp"

#include <cmath>

namespace soilcfd {

void PorosityFlicker::begin(int cells) {
  if (static_cast<int>(lastChange_.size()) != cells) {
    lastChange_.assign(cells, 0.0);
    reversals_.assign(cells, 0);
  }
  worstCell_ = -1;
  worstJump_ = 0.0;
}

void PorosityFlicker::observe(int cell, double before, double after) {
  const double change = after - before;
  if (change == 0.0) return;  // the cycle rests between its jumps: neither a reversal nor a break
  double& last = lastChange_[cell];
  int& run = reversals_[cell];
  run = std::fabs(change + last) <= tolerance_ * std::fabs(change) ? run + 1 : 0;
  last = change;
  if (run >= runs_ && std::fabs(change) > worstJump_) {
    worstJump_ = std::fabs(change);
    worstCell_ = cell;
  }
}

}  // namespace soilcfd
