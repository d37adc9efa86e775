#pragma once
// The fluid force on one grain, as the DEM applies it: host-free, so that it is unit-tested
// without LIGGGHTS. The fix couple/soil holds one GrainDrag and calls, per grain, begin()
// once per sub-cycle (the fluid state is new) and step() at every DEM step. Both work on the
// grain's FluidRecord (written by the adapter) and DragRecord (dem_engine.hpp).
//
// Per DEM step the drag is F = beta (u* - v), with u* the fluid velocity frozen over the
// sub-cycle less the continuity correction (begin()). Implicit drag integrates it with
// velocity Verlet's half-kick so that it neither overshoots the fluid velocity nor loses
// its steady state:
//
//   F_new = (1 - theta) beta (u* - v) + theta F_last,   theta = k / (1 + k),
//   k = beta Gain dt / (2 m)
//
// The backward-Euler half-kick v' = v + dt/(2m) (F' + F_other) with F' = beta (u* - v')
// gives F' = (1 - theta) beta (u* - v) - theta F_other. At any steady state the other
// forces on the grain balance the drag, F_other = -F_last, which is the form above; and
// with it a grain whose velocity does not change (resting on its contacts, frozen, or at
// its terminal velocity) receives exactly beta (u* - v), whatever dt m / beta is. Scaling
// beta alone by 1/(1 + k) instead would leave a resting grain with beta (u* - v)/(1 + k).
// With a stiff contact as well it stays bounded where scaling beta alone diverges (from
// dt/tau_eff = 20 at omega dt = 0.6), for contact stiffnesses up to omega dt = 0.6 at any
// dt/tau_eff tried (to 2000) and to 1.3 at 20 (tests/adapter/GrainDragTest.cpp).
#include <cmath>
#include <memory>

#include "soilcfd/dem_engine.hpp"
#include "soilcfd/drag.hpp"
#include "soilcfd/formulation.hpp"

namespace soilcfd {

struct GrainDragOptions {
  Formulation model = Formulation::B;
  bool buoyancy = true;    // add -rho_f V g (and -V grad p' in model A)
  bool implicit = true;    // the integration above; explicit F = beta (u* - v) otherwise
  bool continuity = true;  // u* answers the grain's own change of velocity (begin())
  double slipTol = 1e-3;   // drag law re-evaluated once the force would change by this (window())
};

// One grain as the DEM holds it.
struct Grain {
  double diameter;  // [m]
  double mass;      // [kg]
  const double* v;  // velocity, 3 components [m/s]
};

class GrainDrag {
 public:
  enum Flags : unsigned { Evaluated = 1u, ExplicitUnstable = 2u, BeyondLaw = 4u };  // BeyondLaw: Re_p > law's range

  GrainDrag(std::unique_ptr<DragLaw> law, const GrainDragOptions& options);

  void setFluid(double rhoFluid, double mu) { rho_ = rhoFluid; mu_ = mu; }
  void setGravity(const double g[3]);
  const GrainDragOptions& options() const { return options_; }
  double gravityMagnitude() const { return gravityMagnitude_; }
  double fluidDensity() const { return rho_; }
  double fluidViscosity() const { return mu_; }
  const DragLaw& law() const { return *law_; }

  // The fluid state is new: keeps the sub-cycle's mean drag (summed over `stepsSummed`
  // steps) as the last one, clears the sums and works out what stays fixed over the
  // sub-cycle. A grain outside the fluid (Cell 0) gets no force.
  void begin(const double* fluid, double* record, const Grain& grain, int stepsSummed) const;

  static bool inFluid(const double* record) { return record[DragRecord::Gain] != 0.0; }

  // One DEM step of a grain in the fluid, at velocity `v`: writes drag + buoyancy to
  // `force` (and to the record's last force), and adds the drag to the sums if
  // `Accumulate`. `grain()` gives the Grain, asked for only when the law is evaluated (its
  // radius and mass are two more cache lines). Returns Flags.
  template <bool Accumulate, class MakeGrain>
  inline unsigned step(const double* fluid, double* record, const double* v, double dt, double force[3],
                       MakeGrain&& grain) const;

  // Drag coefficient the DEM step uses at this porosity and slip: the law's times the
  // formulation's factor.
  double beta(const Grain& grain, double porosity, double slip) const;

 private:
  unsigned evaluate(const double* fluid, double* record, const Grain& grain, double slip, double dt) const;
  // slopeHere: the law's slope at `slip` (evaluated with beta)
  double window(const Grain& grain, double porosity, double slip, double beta, double slopeHere) const;
  static void setWindow(double* record, double slip, double width);

  std::unique_ptr<DragLaw> law_;
  GrainDragOptions options_;
  double rho_ = 0.0, mu_ = 0.0;
  double gravity_[3] = {0.0, 0.0, 0.0};
  double gravityMagnitude_ = 0.0;
};

// Hot path, inline: a few multiplications and the record's three cache lines; the slip is
// compared squared with the window's squared bounds, so the square root is taken only when
// the law is evaluated. The last step's drag is its force less its buoyancy (begin() keeps
// that so).
template <bool Accumulate, class MakeGrain>
inline unsigned GrainDrag::step(const double* fluid, double* r, const double* v, double dt, double force[3],
                                MakeGrain&& grain) const {
  const double gain = r[DragRecord::Gain];
  double ur[3];
  for (int k = 0; k < 3; ++k) ur[k] = r[DragRecord::Wx + k] - gain * v[k];
  const double slip2 = ur[0] * ur[0] + ur[1] * ur[1] + ur[2] * ur[2];
  unsigned flags = 0;
  if (!(slip2 >= r[DragRecord::CacheSlip2Low] && slip2 <= r[DragRecord::CacheSlip2High]))
    flags = evaluate(fluid, r, grain(), std::sqrt(slip2), dt);
  const double beta = r[DragRecord::CacheBeta];
  const double lag = r[DragRecord::CacheLag];
  const double now = (1.0 - lag) * beta;
  for (int k = 0; k < 3; ++k) {
    const double buoyancy = r[DragRecord::Bx + k];
    const double fd = now * ur[k] + lag * (r[DragRecord::ForceX + k] - buoyancy);
    const double total = fd + buoyancy;
    force[k] = total;
    r[DragRecord::ForceX + k] = total;
    if (Accumulate) r[DragRecord::Fx + k] += fd;
  }
  if (Accumulate) r[DragRecord::Beta] += beta;
  return flags;
}

}  // namespace soilcfd
