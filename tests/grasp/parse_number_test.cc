// Numbers in annotation files: a whole token is a number or not (trailing blanks allowed, units
// or garbage not), and out-of-range values are refused.
#include "grasp/parse_number.h"

#include <gtest/gtest.h>

namespace orangesim::grasp::internal {
namespace {

TEST(ParseNumber, AWholeTokenOrNothing) {
  double v = 0;
  EXPECT_TRUE(parseDouble("12.5", v));
  EXPECT_DOUBLE_EQ(v, 12.5);
  EXPECT_TRUE(parseDouble("-3e-2 \r", v));
  EXPECT_DOUBLE_EQ(v, -0.03);
  EXPECT_FALSE(parseDouble("", v));
  EXPECT_FALSE(parseDouble("12px", v));
  EXPECT_FALSE(parseDouble("1e999", v));
  EXPECT_EQ(trimmed("  a b \t\n"), "a b");
  EXPECT_EQ(trimmed(" \t "), "");
}

}  // namespace
}  // namespace orangesim::grasp::internal
