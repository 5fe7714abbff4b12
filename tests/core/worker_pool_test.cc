#include "core/worker_pool.h"

#include <unistd.h>

#include <map>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace orangesim {
namespace {

TEST(WorkerPool, EveryItemIsDoneOnceAndItsLineComesBack) {
  for (int jobs : {1, 3}) {
    WorkerPool pool;
    pool.jobs = jobs;
    std::map<int, std::string> lines;
    std::set<std::string> processes;
    runInWorkers(
        pool, {4, 8, 15, 16, 23, 42},
        [](int item) { return std::to_string(item * item) + " " + std::to_string(getpid()); },
        [&](int item, const std::string& line) {
          EXPECT_FALSE(lines.count(item)) << item;
          lines[item] = line.substr(0, line.find(' '));
          processes.insert(line.substr(line.find(' ') + 1));
        });
    ASSERT_EQ(lines.size(), 6u) << jobs << " jobs";
    EXPECT_EQ(lines[15], "225");
    EXPECT_EQ(lines[42], "1764");
    // One process serially; three workers, none of them this process, otherwise.
    EXPECT_EQ(processes.size(), std::size_t(jobs));
    EXPECT_EQ(processes.count(std::to_string(getpid())), jobs == 1 ? 1u : 0u);
  }
}

TEST(WorkerPool, AWorkerItemsGoToTheWorkerItIsAssigned) {
  WorkerPool pool;
  pool.jobs = 2;
  pool.worker_of = [](int item) { return item / 10; };  // 0-9 to worker 0, 10-19 to worker 1
  std::map<int, std::string> pid_of;
  runInWorkers(
      pool, {1, 11, 2, 12, 3}, [](int) { return std::to_string(getpid()); },
      [&](int item, const std::string& line) { pid_of[item] = line; });
  EXPECT_EQ(pid_of[1], pid_of[2]);
  EXPECT_EQ(pid_of[1], pid_of[3]);
  EXPECT_EQ(pid_of[11], pid_of[12]);
  EXPECT_NE(pid_of[1], pid_of[11]);
}

TEST(WorkerPool, AFreeWorkerTakesTheNextItemWhileAnotherIsBusy) {
  WorkerPool pool;
  pool.jobs = 2;
  std::map<int, std::string> pid_of;
  runInWorkers(
      pool, {0, 1, 2, 3, 4, 5},
      [](int item) {
        if (item == 0) usleep(500 * 1000);  // a long item first: the others go to the free worker
        return std::to_string(getpid());
      },
      [&](int item, const std::string& line) { pid_of[item] = line; });
  ASSERT_EQ(pid_of.size(), 6u);
  for (int item = 2; item < 6; ++item) EXPECT_EQ(pid_of[item], pid_of[1]) << item;
  EXPECT_NE(pid_of[0], pid_of[1]);
}

TEST(WorkerPool, AFailureIsReportedAfterTheFinishedItemsAreHandled) {
  WorkerPool pool;
  pool.jobs = 2;
  std::set<int> handled;
  try {
    runInWorkers(
        pool, {0, 1, 2, 3, 4, 5},
        [](int item) -> std::string {
          if (item == 3) throw Error("item three is broken");
          return "ok";
        },
        [&](int item, const std::string&) { handled.insert(item); });
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("item three is broken"));
  }
  // The worker that failed on 3 takes nothing more; the other one does the rest.
  EXPECT_EQ(handled, (std::set<int>{0, 1, 2, 4, 5}));
}

TEST(WorkerPool, InitRunsInEachWorkerBeforeItsItems) {
  WorkerPool pool;
  pool.jobs = 2;
  int ready = 0;  // each worker's own copy
  pool.init = [&] { ready = 7; };
  std::set<std::string> seen;
  runInWorkers(
      pool, {0, 1, 2, 3}, [&](int) { return std::to_string(ready); },
      [&](int, const std::string& line) { seen.insert(line); });
  EXPECT_EQ(seen, (std::set<std::string>{"7"}));
  EXPECT_EQ(ready, 0);  // set in the workers, not here
}

}  // namespace
}  // namespace orangesim
