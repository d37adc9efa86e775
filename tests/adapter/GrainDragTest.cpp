// The per-grain fluid force of the DEM step (grain_drag.hpp), driven by a velocity Verlet
// step written here as LIGGGHTS does it (half-kick, drift, forces, half-kick): a grain that
// does not move receives the closure's drag exactly, however long dt is beside the grain's
// response time tau_eff = m / (beta Gain); a free grain settles at its terminal velocity;
// stiff drag with a stiff contact stays bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "soilcfd/buoyancy.hpp"
#include "soilcfd/grain_drag.hpp"
#include "soilcfd/settings.hpp"

namespace soilcfd {
namespace {

constexpr double kRhoFluid = 1000.0, kMu = 1e-3, kRhoGrain = 2650.0, kD = 1e-3;
const double kGravity[3] = {0.0, 0.0, -9.81};

std::unique_ptr<GrainDrag> makeDrag(bool implicit, Formulation model = Formulation::B) {
  GrainDragOptions opt;
  opt.implicit = implicit;
  opt.model = model;
  auto drag = std::make_unique<GrainDrag>(
      DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults()), opt);
  drag->setFluid(kRhoFluid, kMu);
  drag->setGravity(kGravity);
  return drag;
}

// One grain in a cell of porosity n with the fluid at velocity u (z), its velocity and
// position integrated by velocity Verlet unless it is frozen.
struct OneGrain {
  const GrainDrag& drag;
  double fluid[FluidRecord::size] = {};
  double record[DragRecord::size] = {};
  double v[3] = {0.0, 0.0, 0.0};
  double z = 0.0, fz = 0.0;
  double mass = kRhoGrain * sphereVolume(kD);
  double springStiffness = 0.0;  // a contact holding the grain at z = 0: f = -K z
  bool frozen = false;
  int steps = 0;
  int evaluations = 0;  // of the last sub-cycle

  OneGrain(const GrainDrag& d, double n, double u) : drag(d) {
    fluid[FluidRecord::Porosity] = n;
    fluid[FluidRecord::Uz] = u;
    fluid[FluidRecord::Cell] = 1.0;
  }
  Grain grain() const { return {kD, mass, v}; }

  double otherForce() const { return -springStiffness * z + mass * kGravity[2]; }

  // One sub-cycle of `n` DEM steps; returns the mean drag (z) the fluid receives.
  double subcycle(int n, double dt) {
    drag.begin(fluid, record, grain(), steps);
    steps = 0;
    evaluations = 0;
    for (int s = 0; s < n; ++s) {
      if (!frozen) {
        v[2] += 0.5 * dt * fz / mass;
        z += dt * v[2];
      }
      double force[3];
      if (drag.step<true>(fluid, record, v, dt, force, [this] { return grain(); }) & GrainDrag::Evaluated)
        ++evaluations;
      fz = otherForce() + force[2];
      if (!frozen) v[2] += 0.5 * dt * fz / mass;
      ++steps;
    }
    return record[DragRecord::Fx + 2] / steps;
  }

  // The closure's drag at this grain's velocity, held steady (the continuity correction is
  // then zero).
  double closureDrag() const {
    const double slip = fluid[FluidRecord::Uz] - v[2];
    return drag.beta(grain(), fluid[FluidRecord::Porosity], std::fabs(slip)) * slip;
  }

  // dt for a given dt_DEM / tau_eff at the slip u
  static double dtFor(const GrainDrag& d, double ratio, double n, double u, double mass) {
    const double gain = 1.0 + (1.0 - n) / n;
    return ratio * mass / (d.beta({kD, mass, nullptr}, n, std::fabs(u)) * gain);
  }
};

const double kRatios[] = {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 100.0};

// A frozen grain in seepage (velocity zero throughout): the closure's drag to 0.1 %. Scaling
// beta alone by 1/(1 + k), k = dt/(2 tau_eff), would miss it by more than 0.1 % from
// dt/tau_eff = 0.002 on.
TEST(GrainDrag, FrozenGrainReceivesTheClosuresDragForAnyDtOverTauEff) {
  auto drag = makeDrag(true);
  const double n = 0.4, u = 2e-3;
  for (double ratio : kRatios) {
    OneGrain g(*drag, n, u);
    g.frozen = true;
    const double dt = OneGrain::dtFor(*drag, ratio, n, u, g.mass);
    double mean = 0.0;
    for (int c = 0; c < 20; ++c) mean = g.subcycle(100, dt);
    EXPECT_NEAR(mean / g.closureDrag(), 1.0, 1e-3) << "dt/tau_eff = " << ratio;
  }
}

// A grain held by a contact (a stiff spring, omega dt = 0.2) against gravity and seepage
// drag: at rest its drag is the closure's to 0.1 %.
TEST(GrainDrag, GrainHeldByAContactReceivesTheClosuresDragForAnyDtOverTauEff) {
  for (auto model : {Formulation::B, Formulation::A}) {
    auto drag = makeDrag(true, model);
    const double n = 0.4, u = 5e-3;
    for (double ratio : kRatios) {
      OneGrain g(*drag, n, u);
      const double dt = OneGrain::dtFor(*drag, ratio, n, u, g.mass);
      g.springStiffness = g.mass * std::pow(0.2 / dt, 2);
      double mean = 0.0;
      for (int c = 0; c < 400; ++c) mean = g.subcycle(100, dt);
      EXPECT_LT(std::fabs(g.v[2]), 1e-6 * u) << "dt/tau_eff = " << ratio;
      EXPECT_NEAR(mean / g.closureDrag(), 1.0, 1e-3) << "dt/tau_eff = " << ratio << " model " << toString(model);
    }
  }
}

// Explicit drag at rest is the closure's by construction.
TEST(GrainDrag, ExplicitDragAtRestIsTheClosuresToo) {
  auto drag = makeDrag(false);
  OneGrain g(*drag, 0.4, 2e-3);
  g.frozen = true;
  const double mean = g.subcycle(100, 1e-6);
  EXPECT_NEAR(mean / g.closureDrag(), 1.0, 1e-12);
}

// A free grain in still water settles at the velocity where drag balances its buoyant
// weight: the closure's balance to 0.2 % (the slip window errs by slip_tol = 0.1 %).
TEST(GrainDrag, FreeGrainSettlesAtTheTerminalVelocity) {
  for (bool implicit : {true, false}) {
    auto drag = makeDrag(implicit);
    OneGrain g(*drag, 1.0, 0.0);
    const double buoyantWeight = (g.mass - kRhoFluid * sphereVolume(kD)) * 9.81;
    for (int c = 0; c < 200; ++c) g.subcycle(100, 1e-5);
    EXPECT_NEAR(g.closureDrag() / buoyantWeight, 1.0, 2e-3) << "implicit " << implicit;
    EXPECT_LT(g.v[2], 0.0);
  }
}

// A grain falling from rest through still water, its slip growing at every step: its slip
// windows are laid ahead of it (grain_drag.cpp). Its velocity stays within slip_tol (1e-3)
// of the one with the law evaluated at every step (slip_tol 0), through the acceleration
// to the terminal velocity, and the law is evaluated at a few of its steps only.
TEST(GrainDrag, AcceleratingGrainFollowsTheLawEvaluatedAtEveryStep) {
  auto windowed = makeDrag(true);
  GrainDragOptions every;
  every.slipTol = 0.0;
  GrainDrag exact(DragRegistry::instance().create("difelice", "test", fixCoupleSoilSettings().defaults()),
                  every);
  exact.setFluid(kRhoFluid, kMu);
  exact.setGravity(kGravity);
  OneGrain a(*windowed, 0.9, 0.0), b(exact, 0.9, 0.0);
  double worst = 0.0;
  int evaluations = 0;
  for (int c = 0; c < 30; ++c) {
    a.subcycle(100, 1e-5);
    b.subcycle(100, 1e-5);
    evaluations += a.evaluations;
    worst = std::fmax(worst, std::fabs(a.v[2] / b.v[2] - 1.0));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(b.v[2], -0.05);  // it got to its terminal velocity (about 0.1 m/s)
  EXPECT_LT(evaluations, 0.2 * 3000);
}

// Stiff drag with a stiff contact (velocity Verlet alone is stable to omega dt = 2; DEM
// practice is 0.1 to 0.3), the grain started at the contact's unloaded point. At
// dt/tau_eff = 20 its motion decays by 1e6 within 6000 steps up to omega dt = 1.3 and it
// comes to rest with the closure's drag (scaling beta alone by 1/(1 + k) grows without
// bound here from omega dt = 0.6 on); at 200 and 2000, up to omega dt = 0.6, it stays
// bounded (it decays by about 1/(2k) per step, k = dt/(2 tau_eff)). Beyond that, with a
// drag law whose beta follows the slip, the step is at the edge of stability.
TEST(GrainDrag, StiffDragWithAStiffContactStaysBounded) {
  auto drag = makeDrag(true);
  const double n = 0.4, u = 5e-3;
  for (double ratio : {20.0, 200.0, 2000.0}) {
    for (double omegaDt : {0.2, 0.6, 1.0, 1.3}) {
      if (ratio > 20.0 && omegaDt > 0.6) continue;
      OneGrain g(*drag, n, u);
      const double dt = OneGrain::dtFor(*drag, ratio, n, u, g.mass);
      g.springStiffness = g.mass * std::pow(omegaDt / dt, 2);
      double early = 0.0, late = 0.0, mean = 0.0;
      for (int c = 0; c < 60; ++c) {
        mean = g.subcycle(100, dt);
        if (c < 10) early = std::fmax(early, std::fabs(g.v[2]));
        if (c >= 50) late = std::fmax(late, std::fabs(g.v[2]));
      }
      ASSERT_TRUE(std::isfinite(g.z)) << ratio << " " << omegaDt;
      EXPECT_GT(early, 0.0);
      if (ratio == 20.0) {
        EXPECT_LT(late, 1e-6 * early) << "omega dt " << omegaDt;
        EXPECT_NEAR(mean / g.closureDrag(), 1.0, 1e-3) << "omega dt " << omegaDt;
      } else {
        EXPECT_LT(late, 2.0 * early) << "dt/tau_eff " << ratio << " omega dt " << omegaDt;
      }
    }
  }
}

// Outside the fluid (Cell 0) a grain has no force and is skipped by the DEM step.
TEST(GrainDrag, GrainOutsideTheFluidHasNoForce) {
  auto drag = makeDrag(true);
  OneGrain g(*drag, 0.4, 1e-3);
  g.subcycle(10, 1e-5);
  g.fluid[FluidRecord::Cell] = 0.0;
  drag->begin(g.fluid, g.record, g.grain(), 10);
  EXPECT_FALSE(GrainDrag::inFluid(g.record));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(g.record[DragRecord::ForceX + k], 0.0);
    EXPECT_EQ(g.record[DragRecord::Bx + k], 0.0);
  }
}

}  // namespace
}  // namespace soilcfd
