// FRACTURE_CHECK / FRACTURE_DCHECK (sim/check.hpp): a failed check throws naming where
// and what; a DCHECK runs only where FRACTURE_DCHECKS_ENABLED says, and costs nothing
// (its condition is not evaluated) where it is off.
#include "sim/check.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

TEST(Check, AFailedCheckThrowsNamingFileLineAndCondition) {
  const int nodes = 3;
  try {
    FRACTURE_CHECK(nodes == 4, "a tet has four nodes");
    FAIL() << "FRACTURE_CHECK(false) did not throw";
  } catch (const fracture::InvariantError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("check_test.cpp:"), std::string::npos) << m;
    EXPECT_NE(m.find("nodes == 4"), std::string::npos) << m;
    EXPECT_NE(m.find("a tet has four nodes"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(FRACTURE_CHECK(nodes == 3, "never built"));
}

TEST(Check, DcheckRunsOnlyWhereEnabled) {
  int evaluated = 0;
  auto fails = [&] { return ++evaluated < 0; };
  if (FRACTURE_DCHECKS_ENABLED) {
    EXPECT_THROW(FRACTURE_DCHECK(fails(), "enabled"), fracture::InvariantError);
    EXPECT_EQ(evaluated, 1);
  } else {
    EXPECT_NO_THROW(FRACTURE_DCHECK(fails(), "compiled out"));
    EXPECT_EQ(evaluated, 0);
  }
}

}  // namespace
