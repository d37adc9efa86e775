#include <gtest/gtest.h>

#include "soilcfd/errors.hpp"
#include "soilcfd/subcycle.hpp"

namespace soilcfd {
namespace {

TEST(SubCycle, AcceptsExactMultipleAndRejectsDriftWithAnActionableMessage) {
  SubCycleSchedule s(1e-5, 100);
  EXPECT_DOUBLE_EQ(s.couplingInterval(), 1e-3);
  EXPECT_NO_THROW(s.checkCfdTimeStep(1e-3, "system/controlDict: deltaT", "fix couple/soil every 100"));
  try {
    s.checkCfdTimeStep(1.01e-3, "system/controlDict: deltaT", "fix couple/soil every 100");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("system/controlDict: deltaT"), std::string::npos);
    EXPECT_NE(m.find("0.001"), std::string::npos);
    EXPECT_NE(m.find("every"), std::string::npos);
  }
  EXPECT_THROW(SubCycleSchedule(1e-5, 0), ConfigError);
  EXPECT_THROW(SubCycleSchedule(0.0, 10), ConfigError);
}

}  // namespace
}  // namespace soilcfd
