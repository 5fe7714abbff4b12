// The logger: shared, its level set by name, a wrong name an error naming the levels.
#include "core/log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"

namespace orangesim {
namespace {

TEST(Log, LevelsAreSetByNameAndAWrongOneIsAnError) {
  EXPECT_EQ(&log(), &log());
  setLogLevel("warn");
  EXPECT_EQ(log().level(), spdlog::level::warn);
  setLogLevel("debug");
  EXPECT_EQ(log().level(), spdlog::level::debug);
  setLogLevel("info");
  EXPECT_EQ(log().level(), spdlog::level::info);
  EXPECT_THAT(testing::errorOf([] { setLogLevel("loud"); }), ::testing::HasSubstr("loud"));
}

}  // namespace
}  // namespace orangesim
