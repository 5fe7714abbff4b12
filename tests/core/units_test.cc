// One pi and its conversions: degrees and radians both ways.
#include "core/units.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(Units, PiAndDegrees) {
  EXPECT_DOUBLE_EQ(kPi, std::acos(-1.0));
  EXPECT_DOUBLE_EQ(degreesToRadians(180), kPi);
  EXPECT_DOUBLE_EQ(radiansToDegrees(kPi / 2), 90);
  EXPECT_DOUBLE_EQ(radiansToDegrees(degreesToRadians(37.5)), 37.5);
  static_assert(degreesToRadians(0) == 0, "usable in constant expressions");
}

}  // namespace
}  // namespace orangesim
