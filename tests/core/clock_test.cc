// Wall-clock timing: seconds since a start, never negative, growing with the time slept.
#include "core/clock.h"

#include <thread>

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(Clock, SecondsSinceCountsTheTimeSlept) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_GE(secondsSince(start), 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double later = secondsSince(start);
  EXPECT_GE(later, 0.02);
  EXPECT_LT(later, 5.0);
}

}  // namespace
}  // namespace orangesim
