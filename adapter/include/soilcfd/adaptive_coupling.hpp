#pragma once
// The coupling interval, decided in one place: how many DEM steps the next sub-cycle runs
// (= the next CFD step), fixed ('every') or adaptive, from what the host measured over the
// step just taken.
//
// Per step the host hands over plain numbers (CouplingStep): the particle rates it measured
// (coupling_rates.hpp), the fluid's max |U|/h, the reductions of the pressure field (max |p|
// and max |p - p_before|, the field lives in the host), the porosity change and the times.
// From them this class
//   - completes the rates: the fluid Courant number over the interval just run, and the
//     relative pressure change: max |p - p_before| / max(max |p|, peak / 10, g h), peak the
//     largest max |p| so far (a decayed excess pressure needs no relative accuracy: its error
//     counts against the load that caused it; p is kinematic, so g h keeps a drained,
//     hydrostatic state from looking fast), less the part a shorter interval would not
//     remove (change_floor.hpp);
//   - runs the guards (stability_guards.hpp), fixed or adaptive;
//   - adaptive only: asks the controller (interval_controller.hpp), lands on the next event
//     (after one it starts again from minSteps and forgets the pressure floor: a new load
//     is a new state), then lands on endTime and on the next write time.
// A fixed run is the same path without a controller: its interval stays `every`.
//
// Landing: a step count k = floor((t_stop - t) / dt + 0.5) that is below the chosen one
// replaces it. OpenFOAM writes at the first step that ends within half its own length of a
// write time, so a step of n that falls short of a write time k steps away must end further
// away than that, or the fields (and the restart point) are written early and a run resumed
// from them counts its write times from there: 1.5 n < k, else n = (2k - 1) / 3.
//
// What a restart must take back (stateText / restore) is the peak pressure, the floor's
// state and the interval chosen at the restart time; the text is the restart point's
// .coupling file:
//   pressurePeak <double>;
//   pressureFloor (<last interval> <last change> <floor>);
//   nextSteps <integer>;
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "soilcfd/change_floor.hpp"
#include "soilcfd/coupling_rates.hpp"
#include "soilcfd/interval_controller.hpp"
#include "soilcfd/stability_guards.hpp"

namespace soilcfd {

// What the host measured over the CFD step just taken, and when it is.
struct CouplingStep {
  CouplingRates rates;             // of the particles (measureParticleRates)
  double maxVelocityPerSize = 0.0; // max over cells of |U| / h [1/s]
  bool pressureMeasured = false;   // false: no field of the step before to compare with
  double maxPressure = 0.0;        // max |p| over cells (kinematic)
  double maxPressureChange = 0.0;  // max |p - p_before| over cells
  double porosityChange = 0.0;     // max |dn| of a cell in the last mapping
  // The jump of the worst cell whose porosity flips back and forth (porosity_flicker.hpp;
  // 0: none), and that cell's centre [m]
  double porosityFlicker = 0.0;
  Vec3 flickerAt;
  double time = 0.0;               // now [s]
  double startTime = 0.0;          // of the run (write times count from it) [s]
  double endTime = 0.0;            // [s]
  double writeInterval = 0.0;      // [s]; 0 if writes are not by run time
  double gravity = 0.0;            // |g| [m/s^2] (the pressure's g h floor; known once the DEM is set up)
};

struct CouplingDecision {
  int steps = 0;                   // of the next sub-cycle
  IntervalLimit limit = IntervalLimit::MaxSteps;  // what set them (adaptive)
  bool adaptive = false;
  CouplingRates rates;             // as completed from the step (for the log)
  std::vector<std::string> warnings;  // of the guards, new this step
  const char* limitName() const { return adaptive ? toString(limit) : "fixed"; }
};

class AdaptiveCoupling {
 public:
  // What does not change during a run: dt_DEM [s], the smallest cell size h [m] (the
  // pressure's g h floor), whether the fix's drag is implicit (guards).
  struct Constants {
    double dtDem = 0.0;
    double cellSize = 0.0;
    bool implicitDrag = true;
  };

  // Fixed interval: `every` DEM steps per CFD step.
  AdaptiveCoupling(const Constants& c, int every);
  // Adaptive: `settings` checked (AdaptiveSettings::validate), `events` the times at which
  // the script changes the loading (any order). The first interval is set by
  // startFrom(deltaT).
  AdaptiveCoupling(const Constants& c, const AdaptiveSettings& settings, std::vector<double> events);

  bool adaptive() const { return controller_ != nullptr; }
  // Defaults if fixed
  const AdaptiveSettings& settings() const { return settings_; }

  // Adaptive: the first interval is the CFD deltaT [s], which must be a whole number of DEM
  // steps (ConfigError naming `where` and the value otherwise). Nothing for a fixed run.
  void startFrom(double deltaT, const std::string& where);

  // The sub-cycle about to run: its steps (the interval decided last).
  int beginSubCycle();
  int nextSteps() const { return nextSteps_; }
  int lastSteps() const { return lastSteps_; }
  // Of the sub-cycle just run [s]
  double interval() const { return lastSteps_ * c_.dtDem; }

  // After the fluid step: the rates completed, the guards run, the next interval decided.
  CouplingDecision decide(const CouplingStep& step);

  // How often each limit set the interval (adaptive), indexed by IntervalLimit
  const std::array<long long, static_cast<int>(IntervalLimit::Count)>& limitCounts() const {
    return limitCount_;
  }
  const StabilityGuards& guards() const { return guards_; }

  // The .coupling text of a restart point (format above), and back: `where` names the
  // file in errors (ConfigError: a keyword missing or twice, a value not a number, not 3
  // numbers for pressureFloor, a nextSteps below 1). An adaptive run resumes with the
  // interval chosen at the restart time; a fixed one keeps `every`.
  std::string stateText() const;
  void restore(const std::string& text, const std::string& where);

 private:
  // The largest step count up to `steps` that does not pass endTime or the next write time
  int stepsToNextStop(int steps, const CouplingStep& s) const;

  Constants c_;
  AdaptiveSettings settings_;
  std::unique_ptr<IntervalController> controller_;
  std::vector<double> events_;  // sorted
  StabilityGuards guards_;
  ChangeFloor pressureFloor_;
  double pressurePeak_ = 0.0;
  int nextSteps_ = 0;
  int lastSteps_ = 0;
  std::array<long long, static_cast<int>(IntervalLimit::Count)> limitCount_{};
};

}  // namespace soilcfd
