#pragma once
// The sub-cycle: N DEM steps per CFD step (the seed's "about 100"). N is set once, by the
// LIGGGHTS fix keyword `every`; the CFD time step must then be exactly N * dt_DEM. A
// mismatch is an error rather than a silent drift between the two clocks.
#include <string>

namespace soilcfd {

class SubCycleSchedule {
 public:
  SubCycleSchedule(double dtDem, int stepsPerCoupling);

  double dtDem() const { return dtDem_; }
  int stepsPerCoupling() const { return steps_; }
  double couplingInterval() const { return dtDem_ * steps_; }

  // Throws ConfigError unless dtCfd equals N dt_DEM to 1e-9 relative; the message names
  // `cfdSource` (e.g. "system/controlDict: deltaT") and `demSource`.
  void checkCfdTimeStep(double dtCfd, const std::string& cfdSource, const std::string& demSource) const;

 private:
  double dtDem_;
  int steps_;
};

}  // namespace soilcfd
