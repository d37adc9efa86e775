// The checks of the numbers users write: NaN and infinity never pass, ranges hold at their
// ends, and the message names the file, the keyword, the value and what is allowed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "soilcfd/checks.hpp"
#include "soilcfd/errors.hpp"

namespace soilcfd {
namespace {

std::string messageOf(double value, const Range& r, bool integer = false) {
  try {
    if (integer) requireInteger("constant/file", "key", value, r, "what it is, unit");
    else requireNumber("constant/file", "key", value, r, "what it is, unit");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Checks, NonFiniteNeverPasses) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Range& r : {Range::any(), Range::above(0), Range::atLeast(-1), Range::open(0, 1)}) {
    EXPECT_FALSE(r.contains(nan));
    EXPECT_FALSE(r.contains(inf));
    EXPECT_FALSE(r.contains(-inf));
  }
  EXPECT_EQ(messageOf(nan, Range::above(0)),
            "constant/file: key = nan is not allowed: it must be a finite number > 0 (what it is, unit)");
  EXPECT_EQ(messageOf(-inf, Range::any()),
            "constant/file: key = -inf is not allowed: it must be a finite number (what it is, unit)");
}

TEST(Checks, RangeEnds) {
  EXPECT_FALSE(Range::above(0).contains(0));
  EXPECT_TRUE(Range::above(0).contains(1e-300));
  EXPECT_TRUE(Range::atLeast(1).contains(1));
  EXPECT_FALSE(Range::open(0, 1).contains(1));
  EXPECT_TRUE(Range::closedOpen(0, 0.1).contains(0));
  EXPECT_FALSE(Range::closedOpen(0, 0.1).contains(0.1));
  EXPECT_EQ(Range::open(0, 1).describe(), "in (0, 1)");
  EXPECT_EQ(Range::closedOpen(0, 0.1).describe(), "in [0, 0.1)");
  EXPECT_EQ(Range::atLeast(1).describe(), ">= 1");
  EXPECT_EQ(messageOf(-1e-6, Range::above(0)),
            "constant/file: key = -1e-06 is not allowed: it must be a finite number > 0 (what it is, unit)");
  EXPECT_EQ(messageOf(0.5, Range::above(0)), "");
}

TEST(Checks, Integers) {
  EXPECT_EQ(messageOf(10, Range::atLeast(1), true), "");
  EXPECT_EQ(messageOf(2.5, Range::atLeast(1), true),
            "constant/file: key = 2.5 is not allowed: it must be a whole number >= 1 (what it is, unit)");
  EXPECT_EQ(messageOf(0, Range::atLeast(1), true),
            "constant/file: key = 0 is not allowed: it must be a whole number >= 1 (what it is, unit)");
}

TEST(Checks, NumbersShownAsWritten) {
  EXPECT_EQ(formatNumber(0.49999961), "0.49999961");
  EXPECT_EQ(formatNumber(1e-3), "0.001");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");
}

TEST(Checks, NonFiniteWords) {
  double x = 0;
  EXPECT_TRUE(parseNonFiniteWord("nan", x));
  EXPECT_TRUE(std::isnan(x));
  EXPECT_TRUE(parseNonFiniteWord("-Infinity", x));
  EXPECT_TRUE(std::isinf(x) && x < 0);
  EXPECT_TRUE(parseNonFiniteWord("INF", x));
  EXPECT_TRUE(std::isinf(x) && x > 0);
  EXPECT_FALSE(parseNonFiniteWord("ten", x));
}

}  // namespace
}  // namespace soilcfd
