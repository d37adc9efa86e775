#include "soilcfd/change_floor.hpp"

#include <algorithm>

namespace soilcfd {

double ChangeFloor::update(double interval, double change) {
  const bool cut = interval <= 0.8 * lastInterval_, grown = interval >= 1.25 * lastInterval_;
  if (lastInterval_ > 0.0 && interval > 0.0 && (cut || grown)) {
    // Through the two points (T1, c1), (T2, c2): c = floor + k T
    const double k = (change - lastChange_) / (interval - lastInterval_);
    const double through = std::clamp(change - std::max(k, 0.0) * interval, 0.0, change);
    // Cut, and the change did not fall with it (nor jumped: a load arriving)
    if (cut && change <= 2.0 * lastChange_) floor_ = through;
    // Grown, and the change grew with it
    else if (grown && k > 0.0) floor_ = std::min(floor_, through);
  }
  floor_ = std::min(floor_, change);
  lastInterval_ = interval;
  lastChange_ = change;
  return floor_;
}

void ChangeFloor::forget() { floor_ = 0.0; }

void ChangeFloor::restore(const std::array<double, 3>& s) {
  lastInterval_ = s[0];
  lastChange_ = s[1];
  floor_ = s[2];
}

}  // namespace soilcfd
