#include "soilcfd/stability_guards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace soilcfd {
namespace {

const char* kName[StabilityGuards::Count] = {"particle Courant", "fluid Courant", "pressure change",
                                              "porosity change", "interval/tau_eff", "dt_DEM/tau_eff",
                                              "entry lag/tau_eff", "porosity flicker"};

}  // namespace

std::vector<std::string> StabilityGuards::check(const CouplingRates& r, int steps, double t) {
  std::vector<std::string> out;
  test(ParticleCourant, r.particleCourant, limits_.particleCourant, steps, t, r, out);
  test(FluidCourant, r.fluidCourant, limits_.fluidCourant, steps, t, r, out);
  flipRun_ = r.pressureChange > limits_.pressureFlip ? flipRun_ + 1 : 0;
  if (flipRun_ >= limits_.pressureFlipSteps)
    test(PressureFlip, r.pressureChange, limits_.pressureFlip, steps, t, r, out);
  test(PorosityChange, r.porosityChange, limits_.porosityChange, steps, t, r, out);
  pendingLag_ = std::max(pendingLag_, r.entryLag);
  if (std::isfinite(r.tauEff) && r.tauEff > 0) {
    test(TauRatio, r.interval / r.tauEff, limits_.tauRatio, steps, t, r, out);
    if (!implicit_) test(ExplicitDrag, dtDem_ / r.tauEff, limits_.explicitDrag, steps, t, r, out);
    test(EntryLag, pendingLag_ / r.tauEff, limits_.entryLag, steps, t, r, out);
    pendingLag_ = 0.0;
  }
  test(PorosityFlicker, r.porosityFlicker, limits_.porosityFlicker, steps, t, r, out);
  return out;
}

void StabilityGuards::test(Kind k, double value, double limit, int steps, double t, const CouplingRates& r,
                           std::vector<std::string>& out) {
  if (!(value > limit)) return;  // NaN passes here; the solver's own checks catch it
  ++count_[k];
  if (value > worst_[k]) {
    worst_[k] = value;
    worstTime_[k] = t;
  }
  if (reported_[k] > 0 && value < 2.0 * reported_[k]) return;
  reported_[k] = value;
  out.push_back(message(k, value, limit, steps, t, r));
}

std::string StabilityGuards::message(Kind k, double value, double limit, int steps, double t,
                                     const CouplingRates& r) const {
  std::ostringstream m;
  m.precision(3);
  m << "coupling guard at t = " << t << " s: " << kName[k] << " " << value << " > " << limit << " ";
  // The interval that would have kept it at the limit (all but the explicit drag scale with it).
  const int fit = std::max(1, static_cast<int>(std::floor(steps * limit / value)));
  const char* remedy = adaptive_ ? (steps > minSteps_ ? "" : " (adaptiveCoupling is at minSteps: lower minSteps)")
                                 : "";
  switch (k) {
    case ParticleCourant:
      m << "(a particle crossed that many cells in one coupling step: its porosity and fluid state lag). ";
      break;
    case FluidCourant:
      m << "(the fluid crossed that many cells in one coupling step). ";
      break;
    case PressureFlip:
      m << "for " << limits_.pressureFlipSteps << " coupling steps running (the pressure changes sign from "
           "one coupling step to the next: the exchange oscillates and grows; with 'continuity no' in a "
           "packing of porosity below 0.5 this happens once the interval is several tau_eff: set "
           "continuity yes). ";
      break;
    case EntryLag:
      m << "(particles entered the fluid unseen for up to that many response times: their entry "
           "deceleration starts late). ";
      break;
    case PorosityChange:
      m << "(a cell's porosity changed that much in one coupling step: the pore pressure answers a "
           "compression late and overshoots). ";
      break;
    case TauRatio:
      m << "(the coupling interval is that many particle response times, beyond the range the stress "
           "suite tested). ";
      break;
    case PorosityFlicker:
      m << "(the porosity of the cell at (" << r.flickerAt.x << ", " << r.flickerAt.y << ", " << r.flickerAt.z
        << ") m went back and forth by that much between the same two values, coupling step after coupling "
           "step: a grain on the cell's face and the pore pressure its jumps drive push each other back and "
           "forth, a limit cycle that does not die out at rest, and the pressure and the fluid forces there "
           "cycle with it; with voidFraction divided a layer of the grain's sub-volumes crosses the face at "
           "once). Remedy, with voidFraction divided or centre: voidFraction trilinear in "
           "constant/couplingProperties, whose porosity follows the grain's position continuously";
      return m.str();
    case ExplicitDrag:
      m << "(explicit drag is unstable above 2). Remedy: fix couple/soil implicit yes, or a DEM timestep "
           "of at most " << dtDem_ * limit / value << " s";
      return m.str();
    case Count: break;
  }
  m << "Remedy: every " << fit << " or fewer DEM steps per CFD step, or adaptiveCoupling in "
       "constant/couplingProperties" << remedy;
  return m.str();
}

std::string StabilityGuards::summary() const {
  std::ostringstream m;
  m.precision(3);
  for (int k = 0; k < Count; ++k)
    if (count_[k] > 0)
      m << "coupling guard: " << kName[k] << " over its limit at " << count_[k] << " coupling steps, worst "
        << worst_[k] << " at t = " << worstTime_[k] << " s\n";
  return m.str();
}

}  // namespace soilcfd
