#include "soilcfd/timers.hpp"

#include <cstdio>

namespace soilcfd {

const char* Timers::name(Phase p) {
  switch (p) {
    case Phase::DEM: return "DEM (LIGGGHTS)";
    case Phase::CFD: return "CFD (fluid solve)";
    case Phase::Locate: return "locate";
    case Phase::VoidFraction: return "void fraction";
    case Phase::Forces: return "forces";
    case Phase::Exchange: return "exchange";
    case Phase::Output: return "output";
    case Phase::Count: break;
  }
  return "?";
}

std::string Timers::breakdown(double wallSeconds) const {
  std::string out = "Timing breakdown (wall seconds, share of the run):\n";
  double sum = 0.0;
  char line[128];
  for (int i = 0; i < static_cast<int>(Phase::Count); ++i) {
    const Phase p = static_cast<Phase>(i);
    sum += seconds(p);
    std::snprintf(line, sizeof line, "  %-18s %10.3f s  %5.1f %%\n", name(p), seconds(p),
                  wallSeconds > 0 ? 100.0 * seconds(p) / wallSeconds : 0.0);
    out += line;
  }
  std::snprintf(line, sizeof line, "  %-18s %10.3f s  %5.1f %%\n", "other", wallSeconds - sum,
                wallSeconds > 0 ? 100.0 * (wallSeconds - sum) / wallSeconds : 0.0);
  out += line;
  std::snprintf(line, sizeof line, "  %-18s %10.3f s\n", "total", wallSeconds);
  out += line;
  return out;
}

}  // namespace soilcfd
