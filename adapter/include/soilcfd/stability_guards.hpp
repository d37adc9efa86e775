#pragma once
// Run-time guards (in the spirit of CFDEMcoupling's checkCouplingInterval): at every
// coupling step the measured rates (coupling_rates.hpp) are held against the limits
// beyond which the coupled physics is not resolved. The first time a limit is passed the
// run says so, with the number and the remedy; it says so again only if the number
// doubles. The end of the run lists how often each limit was passed.
#include <array>
#include <string>
#include <vector>

#include "soilcfd/coupling_rates.hpp"

namespace soilcfd {

struct GuardLimits {
  double particleCourant = 1.0;  // a particle crossed more than a cell unseen
  double fluidCourant = 1.0;
  double pressureFlip = 1.2;     // relative pressure change per step, 3 steps running: above 1
  int pressureFlipSteps = 3;     // the pressure changes sign from step to step (one jump is a load)
  double entryLag = 0.15;        // entry lag / tau_eff: the entry deceleration starts late by that much (docs/user/soilFoam.md)
  double porosityChange = 0.02;  // per coupling step
  double tauRatio = 100.0;       // coupling interval / tau_eff: beyond the tested range
  double explicitDrag = 1.0;     // dt_DEM / tau_eff with explicit drag (unstable at 2)
  double porosityFlicker = 0.0;  // any cell whose porosity flips back and forth (porosity_flicker.hpp)
};

class StabilityGuards {
 public:
  enum Kind { ParticleCourant, FluidCourant, PressureFlip, PorosityChange, TauRatio, ExplicitDrag, EntryLag,
              PorosityFlicker, Count };

  StabilityGuards(const GuardLimits& limits, double dtDem, bool implicitDrag, bool adaptive, int minSteps)
      : limits_(limits), dtDem_(dtDem), implicit_(implicitDrag), adaptive_(adaptive), minSteps_(minSteps) {}

  // Warnings for this step (empty if none is new); `steps` the sub-cycle just run, `t` now.
  std::vector<std::string> check(const CouplingRates& r, int steps, double t);
  // One line per limit passed during the run, empty if none was.
  std::string summary() const;

 private:
  void test(Kind k, double value, double limit, int steps, double t, const CouplingRates& r,
            std::vector<std::string>& out);
  std::string message(Kind k, double value, double limit, int steps, double t, const CouplingRates& r) const;

  GuardLimits limits_;
  double dtDem_;
  bool implicit_, adaptive_;
  int minSteps_;
  std::array<long long, Count> count_{};
  std::array<double, Count> reported_{};  // value last reported (0: never)
  std::array<double, Count> worst_{};
  std::array<double, Count> worstTime_{};
  int flipRun_ = 0;          // consecutive steps over the pressure-flip limit
  double pendingLag_ = 0.0;  // entry lag waiting for a tau_eff to compare with
};

}  // namespace soilcfd
