// The arithmetic a network runs in, by name both ways; a wrong name is an error naming it.
#include "orange/precision.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim::orange {
namespace {

TEST(Precision, NamesBothWays) {
  for (Precision p : {Precision::kFloat32, Precision::kBFloat16})
    EXPECT_EQ(parsePrecision(toString(p)), p);
  EXPECT_EQ(toString(Precision::kFloat32), "fp32");
  EXPECT_EQ(parsePrecision("bf16"), Precision::kBFloat16);
  EXPECT_THAT(testing::errorOf([] { parsePrecision("fp8"); }), ::testing::HasSubstr("fp8"));
}

}  // namespace
}  // namespace orangesim::orange
