#include "core/progress.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(ProgressBar, CountsAdvancesFromManyThreads) {
  ProgressBar::setEnabled(false);
  ProgressBar bar(4000, "test");
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) bar.advance();
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(bar.done(), 4000u);
  EXPECT_GT(bar.rate(), 0.0);
}

TEST(FormatDuration, MinutesAndHours) {
  EXPECT_EQ(formatDuration(0), "0:00");
  EXPECT_EQ(formatDuration(62), "1:02");
  EXPECT_EQ(formatDuration(3723), "1:02:03");
}

}  // namespace
}  // namespace orangesim
