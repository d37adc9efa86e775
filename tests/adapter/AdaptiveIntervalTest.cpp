// The adaptive interval and the guards on hand-made rates: each criterion, when it is the
// tightest, sets the interval to the one that brings its change to its limit; the bounds
// and the growth factor hold; the entry time is found from kinematics.
#include <gtest/gtest.h>

#include <cmath>

#include "soilcfd/change_floor.hpp"
#include "soilcfd/coupling_rates.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/interval_controller.hpp"
#include "soilcfd/stability_guards.hpp"

namespace soilcfd {
namespace {

constexpr double kDt = 1e-5;

CouplingRates quiet(int steps) {
  CouplingRates r;
  r.interval = steps * kDt;
  return r;
}

TEST(AdaptiveInterval, EachCriterionBringsItsChangeToItsLimit) {
  AdaptiveSettings s;
  s.growth = 100.0;  // not the limit here
  IntervalController c(s, kDt);
  // Particle Courant 1.0 over 100 steps, limit 0.5 -> 50 steps
  CouplingRates r = quiet(100);
  r.particleCourant = 1.0;
  IntervalChoice k = c.next(r, 100);
  EXPECT_EQ(k.steps, 50);
  EXPECT_EQ(k.limit, IntervalLimit::ParticleCourant);
  // Porosity change 0.02 over 200 steps, limit 0.005 -> 50
  r = quiet(200);
  r.porosityChange = 0.02;
  EXPECT_EQ(c.next(r, 200).steps, 50);
  EXPECT_EQ(c.next(r, 200).limit, IntervalLimit::PorosityChange);
  // Pressure change 0.01 over 100 steps, limit 0.02 -> 200
  r = quiet(100);
  r.pressureChange = 0.01;
  EXPECT_EQ(c.next(r, 100).steps, 200);
  // Entry in 1.234 ms -> 123 steps
  r = quiet(100);
  r.entryTime = 1.234e-3;
  EXPECT_EQ(c.next(r, 100).steps, 123);
  EXPECT_EQ(c.next(r, 100).limit, IntervalLimit::Entry);
  // tau_eff 20 us, ratio 100 -> 2 ms = 200 steps
  r = quiet(100);
  r.tauEff = 2e-5;
  EXPECT_EQ(c.next(r, 100).steps, 200);
  EXPECT_EQ(c.next(r, 100).limit, IntervalLimit::TauRatio);
}

TEST(AdaptiveInterval, BoundsAndGrowthHold) {
  AdaptiveSettings s;
  s.minSteps = 10;
  s.maxSteps = 1000;
  s.growth = 1.5;
  IntervalController c(s, kDt);
  EXPECT_EQ(c.next(quiet(100), 100).steps, 150);  // nothing changes: grows by 1.5
  EXPECT_EQ(c.next(quiet(100), 100).limit, IntervalLimit::Growth);
  EXPECT_EQ(c.next(quiet(900), 900).steps, 1000);
  EXPECT_EQ(c.next(quiet(900), 900).limit, IntervalLimit::MaxSteps);
  CouplingRates r = quiet(100);
  r.forceChange = 1e3;  // far too fast: shrinks at once, to the floor
  EXPECT_EQ(c.next(r, 100).steps, 10);
  EXPECT_EQ(c.next(r, 100).limit, IntervalLimit::MinSteps);
  r.forceChange = std::nan("");
  EXPECT_EQ(c.next(r, 100).steps, 150);  // a NaN rate is no criterion
}

TEST(AdaptiveInterval, SettingsOutOfRangeNameTheKeyword) {
  AdaptiveSettings s;
  s.maxSteps = 5;
  try {
    s.validate("constant/couplingProperties: adaptiveCoupling");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("adaptiveCoupling: maxSteps"), std::string::npos);
  }
  s = AdaptiveSettings();
  s.growth = 1.0;
  EXPECT_THROW(s.validate("x"), ConfigError);
  s = AdaptiveSettings();
  s.porosityChange = 1.5;
  EXPECT_THROW(s.validate("x"), ConfigError);
}

TEST(CouplingRates, EntryTimeFromKinematics) {
  const Box water{{0, 0, 0}, {1, 1, 0.1}};
  // 2 cm above the surface, falling at 0.5 m/s with gravity: 0.02 = 0.5 t + 4.905 t^2
  const double t = timeToReach(water, {0.5, 0.5, 0.12}, {0, 0, -0.5}, 9.81);
  EXPECT_NEAR(0.5 * t + 0.5 * 9.81 * t * t, 0.02, 1e-12);
  EXPECT_TRUE(std::isinf(timeToReach(water, {0.5, 0.5, 0.12}, {0, 0, 0.5}, 9.81)));  // moving away
  EXPECT_TRUE(std::isinf(timeToReach(water, {0.5, 0.5, 0.05}, {0, 0, -0.5}, 9.81)));  // inside
  EXPECT_NEAR(timeToReach(water, {0.5, 0.5, 0.12}, {0, 0, -0.5}, 0.0), 0.04, 1e-12);
  EXPECT_NEAR(depthInside(water, {0.5, 0.5, 0.09}), 0.01, 1e-12);
}

TEST(StabilityGuards, WarnOnceWithTheNumberAndTheRemedyThenOnlyWhenItDoubles) {
  StabilityGuards g(GuardLimits(), kDt, true, false, 10);
  CouplingRates r = quiet(300);
  r.particleCourant = 3.0;  // limit 1 -> every 100
  auto w = g.check(r, 300, 0.5);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("particle Courant 3"), std::string::npos);
  EXPECT_NE(w[0].find("every 100 or fewer"), std::string::npos);
  r.particleCourant = 4.0;
  EXPECT_TRUE(g.check(r, 300, 0.6).empty());  // not doubled
  r.particleCourant = 7.0;
  EXPECT_EQ(g.check(r, 300, 0.7).size(), 1u);
  EXPECT_NE(g.summary().find("over its limit at 3 coupling steps, worst 7"), std::string::npos);
  // Explicit drag: dt_DEM / tau 2.5 -> the timestep that keeps it at 1
  StabilityGuards e(GuardLimits(), kDt, false, false, 10);
  r = quiet(100);
  r.tauEff = 4e-6;
  bool found = false;
  for (const auto& m : e.check(r, 100, 0.1))
    found = found || (m.find("dt_DEM/tau_eff 2.5") != std::string::npos && m.find("implicit yes") != std::string::npos);
  EXPECT_TRUE(found);
  // The pressure flipping sign: three steps running before it speaks (one jump is a load)
  StabilityGuards f(GuardLimits(), kDt, true, false, 10);
  r = quiet(100);
  r.pressureChange = 2.0;
  EXPECT_TRUE(f.check(r, 100, 0.1).empty());
  EXPECT_TRUE(f.check(r, 100, 0.2).empty());
  auto flip = f.check(r, 100, 0.3);
  ASSERT_EQ(flip.size(), 1u);
  EXPECT_NE(flip[0].find("changes sign"), std::string::npos);
  // A quiet run says nothing
  StabilityGuards q(GuardLimits(), kDt, true, false, 10);
  EXPECT_TRUE(q.check(quiet(100), 100, 0.1).empty());
  EXPECT_TRUE(q.summary().empty());
}

TEST(ChangeFloor, FoundOnlyWhereACutIntervalLeavesTheChangeAsItWas) {
  // A change proportional to the interval (a pore pressure dissipating): no floor, whether
  // the interval is cut or grown.
  ChangeFloor proportional;
  for (double T : {100.0, 50.0, 25.0, 40.0, 60.0, 30.0}) EXPECT_NEAR(proportional.update(T, 2e-4 * T), 0.0, 1e-15);
  // A decaying process: each cut also meets a smaller rate. Still no floor.
  ChangeFloor decaying;
  double rate = 4e-4;
  for (double T : {100.0, 50.0, 25.0, 12.0, 18.0, 27.0}) {
    EXPECT_EQ(decaying.update(T, rate * T), 0.0);
    rate *= 0.7;
  }
  // The incompressible pressure's answer to moving grains: 3 % whatever the interval. The
  // first cut shows it; the controller then sees nothing to shrink for.
  ChangeFloor noise;
  EXPECT_EQ(noise.update(100, 0.03), 0.0);
  EXPECT_NEAR(noise.update(50, 0.03), 0.03, 1e-15);
  EXPECT_NEAR(noise.update(75, 0.03), 0.03, 1e-15);   // grown, the change did not grow: kept
  // Half noise, half proportional: c = 0.01 + 2e-4 T
  ChangeFloor mixed;
  mixed.update(100, 0.01 + 2e-4 * 100);
  EXPECT_NEAR(mixed.update(60, 0.01 + 2e-4 * 60), 0.01, 1e-12);
  EXPECT_NEAR(mixed.update(90, 0.01 + 2e-4 * 90), 0.01, 1e-12);
  // A load arriving right after a cut: the change jumps; that is no floor
  ChangeFloor load;
  load.update(100, 0.001);
  EXPECT_EQ(load.update(10, 0.5), 0.0);
  // The cloud's pressure: a little larger at the shorter interval. A floor, and forgotten
  // at an event.
  ChangeFloor cloud;
  cloud.update(15, 0.064);
  EXPECT_NEAR(cloud.update(10, 0.078), 0.078, 1e-15);
  cloud.forget();
  EXPECT_EQ(cloud.floor(), 0.0);
  // Never above the change seen
  EXPECT_NEAR(noise.update(75, 0.01), 0.01, 1e-15);
  // Restart: the state carries over exactly
  ChangeFloor resumed;
  resumed.restore(noise.state());
  EXPECT_EQ(resumed.update(40, 0.01), noise.update(40, 0.01));
}

TEST(AdaptiveInterval, PressureCutsByTheGrowthFactorAtMostStabilityAtOnce) {
  AdaptiveSettings s;  // growth 1.5, minSteps 10
  IntervalController c(s, kDt);
  CouplingRates r = quiet(300);
  r.pressureChange = 1.0;  // fifty times its limit: proportionally 300 -> 6
  EXPECT_EQ(c.next(r, 300).steps, 200);
  EXPECT_EQ(c.next(r, 300).limit, IntervalLimit::PressureChange);
  r.pressureChange = 0.025;  // a cut by less than 1.5 is taken as it comes: 300 -> 240
  EXPECT_NEAR(c.next(r, 300).steps, 240, 1);
  r = quiet(300);
  r.particleCourant = 10.0;  // twenty times its limit: 300 -> 15 at once
  EXPECT_EQ(c.next(r, 300).steps, 15);
  EXPECT_EQ(c.next(r, 300).limit, IntervalLimit::ParticleCourant);
}

TEST(AdaptiveInterval, PressureLimitsOnlyThePartAboveItsFloor) {
  AdaptiveSettings s;
  s.growth = 100.0;
  IntervalController c(s, kDt);
  CouplingRates r = quiet(100);
  r.pressureChange = 0.03;  // over the limit 0.02: alone it cuts 100 -> 66
  EXPECT_EQ(c.next(r, 100).steps, 66);
  r.pressureFloor = 0.02;   // 0.01 of it grows with the interval -> 200
  EXPECT_EQ(c.next(r, 100).steps, 200);
  r.pressureFloor = 0.03;   // none of it does: not a limit
  EXPECT_NE(c.next(r, 100).limit, IntervalLimit::PressureChange);
}

}  // namespace
}  // namespace soilcfd
