#include "core/progress.h"

#include <algorithm>
#include <chrono>
#include <string>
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

// Where stderr is a log, whole lines (no carriage returns or terminal codes), one per period.
TEST(ProgressBar, WritesPlainLinesToALog) {
  ProgressBar::setLogLines(std::chrono::milliseconds(0));
  ::testing::internal::CaptureStderr();
  {
    ProgressBar bar(3, "images", "img");
    for (int i = 0; i < 3; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      bar.advance();
    }
  }
  const std::string log = ::testing::internal::GetCapturedStderr();
  ProgressBar::setEnabled(false);
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  EXPECT_EQ(log.find('\033'), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 4) << log;  // 3 advances and the end
  EXPECT_NE(log.find("images [##########....................] 1/3"), std::string::npos) << log;
  EXPECT_NE(log.find("3/3"), std::string::npos) << log;
  EXPECT_NE(log.find("elapsed"), std::string::npos) << log;
}

TEST(FormatDuration, MinutesAndHours) {
  EXPECT_EQ(formatDuration(0), "0:00");
  EXPECT_EQ(formatDuration(62), "1:02");
  EXPECT_EQ(formatDuration(3723), "1:02:03");
}

}  // namespace
}  // namespace orangesim
