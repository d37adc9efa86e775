// What every drag law has unless it says better.
#include <cmath>

#include "soilcfd/drag.hpp"

namespace soilcfd {

// A one-sided difference over a 1 % larger slip; at zero slip, the slope there is zero
// (every law is finite and smooth as the slip goes to zero).
double DragLaw::slope(const DragInput& in) const {
  if (!(in.slip > 0.0)) return 0.0;
  const double b1 = beta(in);
  DragInput up = in;
  up.slip *= 1.01;
  const double b2 = beta(up);
  return b1 > 0.0 && b2 > 0.0 ? std::log(b2 / b1) / std::log(1.01) : 0.0;
}

double DragLaw::betaAndSlope(const DragInput& in, double* s) const {
  *s = slope(in);
  return beta(in);
}

double DragLaw::slopeBound(const DragInput& in, double slopeHere, double upTo) const {
  DragInput there = in;
  there.slip = upTo;
  return std::fmax(std::fabs(slopeHere), std::fabs(slope(there)));
}

double DragLaw::maxReynolds() const { return HUGE_VAL; }

}  // namespace soilcfd
