// SIGKILL at random moments: `run` and `dataset generate` are killed again and again while they
// work, resumed each time, and must end with exactly what one uninterrupted run writes, nothing
// lost and nothing twice: 14 kills of the run and 12 of the set, at times drawn from a fixed
// seed.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "testutil/command.h"
#include "testutil/records.h"
#include "testutil/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using orangesim::testing::readFile;
using orangesim::testing::runCommand;
using orangesim::testing::TempDir;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// Starts `orangesim ARGS` (output to LOG) and SIGKILLs it after `after`; returns true when it
// finished by itself first (exit 0), false when it was killed.
bool runAndKill(const std::string& args, const std::string& log, std::chrono::milliseconds after) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // its own group: the kill reaches the workers it forks too
    const std::string command = std::string(ORANGESIM_BINARY) + " " + args + " >>" + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);
  const auto deadline = std::chrono::steady_clock::now() + after;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Kills at moments drawn as fractions of `whole` (how long the uninterrupted run took here, so
// that they land while it works on a faster or slower machine alike): `count` kills in [lo, hi]
// for each window, in turn, each resuming what the last left; then lets it finish. Returns how
// many kills landed (a run that ended first was not killed).
struct KillWindow {
  int count;
  double lo, hi;
};
int killedAndResumed(const std::string& args, const std::string& log,
                     std::chrono::milliseconds whole, const std::vector<KillWindow>& windows,
                     std::uint32_t seed) {
  std::mt19937 rng(seed);
  int landed = 0;
  for (const KillWindow& w : windows) {
    std::uniform_int_distribution<int> moment(int(w.lo * double(whole.count())),
                                              int(w.hi * double(whole.count())));
    for (int k = 0; k < w.count; ++k)
      if (!runAndKill(args, log, std::chrono::milliseconds(moment(rng)))) ++landed;
  }
  EXPECT_TRUE(runAndKill(args, log, std::chrono::minutes(10))) << readFile(log);
  return landed;
}

// Runs `orangesim ARGS` to its end; returns how long it took (and fails the test unless exit 0).
std::chrono::milliseconds timedRun(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = runCommand(std::string(ORANGESIM_BINARY) + " " + args + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.out;
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                               start);
}

// trials.jsonl as a set of lines without their timing fields, and how many lines it has.
std::multiset<std::string> trialRecords(const std::string& path, std::size_t* lines) {
  std::multiset<std::string> out;
  std::istringstream in(readFile(path));
  *lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    ++*lines;
    out.insert(orangesim::testing::withoutTiming(json::parse(line)).dump());
  }
  return out;
}

TEST(Kill, ARunKilledAtRandomMomentsEndsAsAnUninterruptedOne) {
  TempDir dir;
  const std::string args =
      "run " + kRoot + "/experiments/ci/one_object.yaml --trials 3 --jobs 2 --no-images --out ";
  const auto whole_time = timedRun(args + (dir / "whole"));
  // A killed trial starts again from nothing, so any moment before the end is a kill.
  // Ten kills before the first trials can end (a killed trial starts again from nothing), then
  // four later ones, which may let trials finish and be resumed from.
  const int landed = killedAndResumed(args + (dir / "killed") + " --resume", dir / "log",
                                      whole_time, {{10, 0.03, 0.4}, {4, 0.5, 0.9}}, 22);
  EXPECT_GE(landed, 10) << "the kills must land while it works";
  std::size_t whole_lines = 0, killed_lines = 0;
  const auto whole = trialRecords(dir / "whole/trials.jsonl", &whole_lines);
  const auto killed = trialRecords(dir / "killed/trials.jsonl", &killed_lines);
  EXPECT_EQ(killed_lines, whole_lines) << "a trial lost or written twice";
  EXPECT_EQ(killed, whole);
  EXPECT_EQ(readFile(dir / "killed/summary.csv"), readFile(dir / "whole/summary.csv"));
}

// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> filesOf(const std::string& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = readFile(e.path());
  return out;
}

TEST(Kill, ADatasetGenerationKilledAtRandomMomentsEndsByteIdentical) {
  TempDir dir;
  const std::string args =
      "dataset generate --images 48 --views 2 --objects box,cylinder --size 96 "
      "--centers 3 --angles 2 --jaws 2 --seed 5 --jobs 2 --no-progress --out ";
  const auto whole_time = timedRun(args + (dir / "whole"));
  // The images done are kept, so the kills together take less than the whole run's time.
  const int landed = killedAndResumed(args + (dir / "killed") + " --resume", dir / "log",
                                      whole_time, {{12, 0.01, 0.08}}, 7);
  EXPECT_GE(landed, 10) << "the kills must land while it works";
  auto whole = filesOf(dir / "whole"), killed = filesOf(dir / "killed");
  // The log has a line an image, in the order the images finished: compare it as a set.
  auto lines = [](const std::string& text) {
    std::multiset<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      out.insert(orangesim::testing::withoutTiming(json::parse(line)).dump());
    }
    return out;
  };
  EXPECT_EQ(lines(killed["generation_log.jsonl"]), lines(whole["generation_log.jsonl"]))
      << "an image lost or logged twice";
  whole.erase("generation_log.jsonl");
  killed.erase("generation_log.jsonl");
  ASSERT_EQ(killed.size(), whole.size());
  for (const auto& [name, bytes] : whole) {
    // The scene files record how long their image took; the rest of them must be equal too.
    if (name.size() > 5 && name.substr(name.size() - 5) == ".json")
      EXPECT_EQ(orangesim::testing::withoutTiming(json::parse(killed[name])),
                orangesim::testing::withoutTiming(json::parse(bytes)))
          << name << " differs";
    else
      EXPECT_EQ(killed[name], bytes) << name << " differs";
  }
}

}  // namespace
