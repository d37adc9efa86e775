// A cell whose porosity flips back and forth between the same two values (a grain on its
// face in a limit cycle with the pore pressure, porosity_flicker.hpp) is found; cells whose
// porosity changes as grains really move are not. The cycle below is the one traced in a
// wet sandpile at rest (docs/validation/sandpile.md): two cells exchanging 0.00344 every
// second coupling step, period 4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "soilcfd/porosity_flicker.hpp"
#include "soilcfd/stability_guards.hpp"

namespace soilcfd {
namespace {

constexpr double kJump = 0.003440373494;

// The traced cycle: cell 1 at A, B, B, A, A, B, ... and cell 2 the other way; cell 0 still.
struct TracedCycle {
  double n[3] = {0.9124, 0.45482, 0.4405};
  int step = 0;
  void next(PorosityFlicker& f) {
    f.begin(3);
    const bool jump = step % 2 == 1;
    const double sign = (step / 2) % 2 == 0 ? 1.0 : -1.0;
    for (int c = 0; c < 3; ++c) {
      double after = n[c];
      if (jump && c > 0) after += (c == 1 ? sign : -sign) * kJump;
      f.observe(c, n[c], after);
      n[c] = after;
    }
    ++step;
  }
};

TEST(PorosityFlicker, FindsTheTracedLimitCycleAfterEightReversals) {
  PorosityFlicker f;
  TracedCycle cycle;
  int firstMarked = -1;
  for (int s = 0; s < 40; ++s) {
    cycle.next(f);
    if (f.worstCell() >= 0 && firstMarked < 0) firstMarked = s;
  }
  // Jumps at steps 1, 3, 5, ...: the first undoes nothing, the 9th jump is the 8th reversal
  EXPECT_EQ(firstMarked, 17);
  EXPECT_NEAR(f.worstJump(), kJump, 1e-15);
  EXPECT_GE(f.worstCell(), 1);
}

TEST(PorosityFlicker, GrainsThatMoveAreNotACycle) {
  PorosityFlicker f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  double settling = 0.9, jitter = 0.5, arriving = 1.0;
  for (int s = 0; s < 500; ++s) {
    f.begin(3);
    f.observe(0, settling, settling - 1e-4 * std::exp(-0.01 * s));  // a bed compacting
    settling -= 1e-4 * std::exp(-0.01 * s);
    const double j = jitter + u(rng);  // grains rattling: changes that do not undo each other exactly
    f.observe(1, jitter, j);
    jitter = j;
    const double a = s % 3 == 0 ? arriving - 0.007 : arriving;  // a grain arriving every third step
    f.observe(2, arriving, a);
    arriving = a;
    EXPECT_EQ(f.worstCell(), -1) << "step " << s;
  }
}

TEST(PorosityFlicker, AChangeThatDoesNotUndoTheLastBreaksTheRun) {
  PorosityFlicker f;
  double n = 0.5;
  for (int s = 0; s < 7; ++s) {  // 7 reversals
    f.begin(1);
    const double after = n + (s % 2 == 0 ? kJump : -kJump);
    f.observe(0, n, after);
    n = after;
  }
  f.begin(1);
  f.observe(0, n, n + 0.5 * kJump);  // a grain moved on: the run starts again
  n += 0.5 * kJump;
  for (int s = 0; s < 7; ++s) {
    f.begin(1);
    const double after = n + (s % 2 == 0 ? -0.5 * kJump : 0.5 * kJump);
    f.observe(0, n, after);
    n = after;
    EXPECT_EQ(f.worstCell(), -1);
  }
}

TEST(PorosityFlicker, TheGuardNamesTheCellAndTheRemedyOnce) {
  StabilityGuards g(GuardLimits(), 1e-5, true, false, 10);
  CouplingRates r;
  r.interval = 1e-3;
  EXPECT_TRUE(g.check(r, 100, 2.5).empty());
  r.porosityFlicker = kJump;
  r.flickerAt = {0.0221, 0.0033, 0.0108};
  auto w = g.check(r, 100, 2.516);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("porosity flicker 0.00344"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("(0.0221, 0.0033, 0.0108) m"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("voidFraction trilinear"), std::string::npos) << w[0];
  EXPECT_TRUE(g.check(r, 100, 2.518).empty());  // said once while it does not double
  EXPECT_NE(g.summary().find("porosity flicker over its limit at 2 coupling steps"), std::string::npos)
      << g.summary();
}

}  // namespace
}  // namespace soilcfd
