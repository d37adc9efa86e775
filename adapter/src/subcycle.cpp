#include "soilcfd/subcycle.hpp"

#include <cmath>
#include <sstream>

#include "soilcfd/errors.hpp"

namespace soilcfd {

SubCycleSchedule::SubCycleSchedule(double dtDem, int stepsPerCoupling)
    : dtDem_(dtDem), steps_(stepsPerCoupling) {
  if (!(dtDem > 0.0)) throw ConfigError("DEM timestep must be positive");
  if (stepsPerCoupling < 1) throw ConfigError("DEM steps per coupling must be >= 1");
}

void SubCycleSchedule::checkCfdTimeStep(double dtCfd, const std::string& cfdSource,
                                        const std::string& demSource) const {
  const double expected = couplingInterval();
  if (std::abs(dtCfd - expected) <= 1e-9 * expected) return;
  std::ostringstream msg;
  msg.precision(12);
  msg << cfdSource << " = " << dtCfd << " s does not match " << demSource << ": "
      << steps_ << " DEM steps x " << dtDem_ << " s = " << expected
      << " s; set deltaT to " << expected << " or change the fix keyword 'every'";
  throw ConfigError(msg.str());
}

}  // namespace soilcfd
