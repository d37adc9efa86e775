#include "soilcfd/grain_drag.hpp"

#include <utility>

#include "soilcfd/buoyancy.hpp"

namespace soilcfd {

GrainDrag::GrainDrag(std::unique_ptr<DragLaw> law, const GrainDragOptions& options)
    : law_(std::move(law)), options_(options) {}

void GrainDrag::setGravity(const double g[3]) {
  for (int k = 0; k < 3; ++k) gravity_[k] = g[k];
  gravityMagnitude_ = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

void GrainDrag::begin(const double* s, double* r, const Grain& grain, int stepsSummed) const {
  // How fast the exchanged force changes tells the adaptive interval and the guards
  // (coupling_rates.hpp): the mean of the sub-cycle that ends is kept before the sums restart.
  if (stepsSummed > 0)
    for (int k = 0; k < 3; ++k) r[DragRecord::LastFx + k] = r[DragRecord::Fx + k] / stepsSummed;
  r[DragRecord::Fx] = r[DragRecord::Fy] = r[DragRecord::Fz] = r[DragRecord::Beta] = 0.0;
  setWindow(r, 0.0, -1.0);  // the porosity is new: evaluate the drag law again
  if (s[FluidRecord::Cell] == 0.0) {  // not in the fluid: no force, no cost in the DEM steps
    r[DragRecord::Gain] = 0.0;
    for (int k = 0; k < 3; ++k) r[DragRecord::ForceX + k] = r[DragRecord::Bx + k] = 0.0;
    return;
  }
  // Continuity correction: the fluid velocity seen over the sub-cycle answers the grain's
  // own change of velocity since its start as the mixture's continuity n U + (1 - n) v =
  // const requires, U* = U_n - a (v - v_n) with a = (1 - n)/n. Without it the grains of a
  // packing, relaxing within tau_eff to the frozen U_n, hand the next fluid step -a times
  // their velocity: for n < 0.5 that alternates and grows once the interval is several
  // tau_eff (docs/validation/stress.md). At a steady state v = v_n: no effect. The slip is then
  // U* - v = W - Gain v with W = U_n + a v_n and Gain = 1 + a.
  const double n = s[FluidRecord::Porosity];
  const double a = options_.continuity ? (1.0 - n) / n : 0.0;
  r[DragRecord::Gain] = 1.0 + a;
  const double volume = sphereVolume(grain.diameter);
  double archimedes[3] = {0.0, 0.0, 0.0};
  if (options_.buoyancy) store3(buoyancy(grain.diameter, rho_, load3(gravity_)), archimedes);
  for (int k = 0; k < 3; ++k) {
    r[DragRecord::Wx + k] = s[FluidRecord::Ux + k] + a * grain.v[k];
    double fb = archimedes[k];
    if (options_.buoyancy && options_.model == Formulation::A) fb -= volume * s[FluidRecord::GradPx + k];
    // The last step's drag (ForceX - Bx) is what the implicit step carries on: kept as the
    // buoyancy changes
    r[DragRecord::ForceX + k] += fb - r[DragRecord::Bx + k];
    r[DragRecord::Bx + k] = fb;
  }
}

double GrainDrag::beta(const Grain& grain, double n, double slip) const {
  return law_->beta({grain.diameter, rho_, mu_, n, slip}) * dragFactor(options_.model, n);
}

// The law (for Di Felice a log, two exps and a pow: most of the per-step cost) is kept with
// its implicit lag factor and slip window until the slip leaves the window.
//
// A grain whose slip left its window through the same bound as the last time is
// accelerating or slowing down: its next window is laid ahead of it, the slip now at the
// end it came from, so that it lasts about twice as many steps before the law is evaluated
// again. The beta kept is then that of the window's centre, beta (1 + s w / u) to first
// order in the slope s, so that the force errs at either end of the window by what a
// centred window allows, and follows the slip without the centred window's lag behind it.
// A grain whose slip jitters (a packing's) leaves by either bound in turn and keeps centred
// windows; an evaluation that no bound forced (the sub-cycle's first) is centred too, so
// that a grain at a steady state gets its law's beta exactly.
unsigned GrainDrag::evaluate(const double* s, double* r, const Grain& grain, double slip, double dt) const {
  const double n = s[FluidRecord::Porosity];
  const bool leftWindow = r[DragRecord::CacheSlip2Low] != HUGE_VAL;
  const double way = slip > r[DragRecord::CacheSlip] ? 1.0 : -1.0;
  const double direction = leftWindow && way == r[DragRecord::CacheTrend] ? way : 0.0;
  if (leftWindow) r[DragRecord::CacheTrend] = way;
  double slope = 0.0;
  double b = law_->betaAndSlope({grain.diameter, rho_, mu_, n, slip}, &slope) * dragFactor(options_.model, n);
  unsigned flags = Evaluated;
  if (particleReynolds({grain.diameter, rho_, mu_, n, slip}) > law_->maxReynolds()) flags |= BeyondLaw;
  const double width = window(grain, n, slip, b, slope);
  double centre = slip;
  // Laid ahead where the first order holds (the window's own bound: beta changes by at most
  // a fifth across it) and the window stays on positive slips
  const bool ahead = direction != 0.0 && slip > 0.0 && width > 0.0 && width != HUGE_VAL &&
                     std::fabs(slope) * width <= 0.2 * slip && slip + direction * 2.0 * width > 0.0;
  if (ahead) {
    centre = slip + direction * width;
    b *= 1.0 + slope * (centre - slip) / slip;
  }
  const double k = 0.5 * b * r[DragRecord::Gain] * dt / grain.mass;
  double lag = 0.0;
  if (options_.implicit) lag = k / (1.0 + k);
  else if (k > 1.0) flags |= ExplicitUnstable;  // dt beyond 2 m/beta: explicit drag grows
  r[DragRecord::CacheBeta] = b;
  r[DragRecord::CacheLag] = lag;
  setWindow(r, centre, width);
  return flags;
}

// The window |slip - CacheSlip| <= width as bounds on the squared slip (a negative
// window: none, evaluate at every step; an infinite one: never again in this sub-cycle).
void GrainDrag::setWindow(double* r, double slip, double width) {
  r[DragRecord::CacheSlip] = slip;
  if (!(width >= 0.0)) {
    r[DragRecord::CacheSlip2Low] = HUGE_VAL;
    r[DragRecord::CacheSlip2High] = -HUGE_VAL;
    return;
  }
  const double low = slip - width, high = slip + width;
  r[DragRecord::CacheSlip2Low] = low > 0.0 ? low * low : -1.0;
  r[DragRecord::CacheSlip2High] = high * high;  // infinite for an infinite window
}

// A slip change w moves beta by about beta s w / u, with s = dln(beta)/dln(slip) the law's
// sensitivity, and the force beta u by beta s w (u + w) / u; the window keeps that within
// slipTol of the larger of the drag and the grain's weight in the fluid. So where the drag
// carries the grain (settling, seepage) beta errs by about slipTol, and where it is small
// beside the weight (a packing's grains jittering about zero slip, Stokes regime: s -> 0)
// the window is wide. Slips below that of Re = 1e-3 count as that one; s is taken as the
// law's bound on it up to the window's far end (DragLaw::slopeBound: it grows with the slip
// in the Stokes regime), and a window never spans more than a 20 % change of beta.
// Negative: evaluate at every step; infinite: beta does not depend on the slip.
double GrainDrag::window(const Grain& grain, double n, double slip, double b, double slopeHere) const {
  if (options_.slipTol <= 0.0) return -1.0;
  const double d = grain.diameter;
  const double floor = 1e-3 * mu_ / (n * rho_ * d);
  const double u = slip > floor ? slip : floor;
  const double buoyant = options_.buoyancy ? rho_ * sphereVolume(d) : 0.0;
  const double weight = std::fabs(grain.mass - buoyant) * gravityMagnitude_;
  const double allowed = options_.slipTol * std::fmax(b * slip, weight);
  auto width = [&](double sensitivity) {
    if (!(sensitivity > 0.0)) return HUGE_VAL;
    const double perSlip = b * sensitivity / u;  // force change per (slip change x slip)
    const double w = 0.5 * (-slip + std::sqrt(slip * slip + 4.0 * allowed / perSlip));
    return std::fmin(w, 0.2 * u / sensitivity);
  };
  const double sHere = u == slip ? slopeHere : law_->slope({d, rho_, mu_, n, u});
  const double w0 = width(std::fabs(sHere));
  if (w0 == HUGE_VAL) return w0;
  return width(law_->slopeBound({d, rho_, mu_, n, u}, sHere, u + w0));
}

}  // namespace soilcfd
