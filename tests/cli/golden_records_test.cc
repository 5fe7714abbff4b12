// Behaviour held to its record: the scripted holds of experiments/hold/ and the robot experiment
// on seed 1 (experiments/ycb_per_arm.yaml, the shipped model) give exactly the records in
// testdata/ (scripts/golden_records.py wrote them), timing fields aside. A change that is meant
// to change what the simulator does reruns that script and says so; any other change must leave
// these tests passing. The robot's records are per class of CPU (AVX-512 or AVX2), which rounds
// the network's floats its own way.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "orange/precision.h"
#include "testutil/command.h"
#include "testutil/records.h"
#include "testutil/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using orangesim::testing::withoutTiming;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

std::string runProgram(const std::string& args, int* status) {
  const std::string cmd = std::string(ORANGESIM_BINARY) + " " + args + " 2>/dev/null";
  const orangesim::testing::CommandResult r = orangesim::testing::runCommand(cmd);
  *status = r.status;
  return r.out;
}

std::vector<json> jsonLines(std::istream& in) {
  std::vector<json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() == '{') out.push_back(withoutTiming(json::parse(line)));
  return out;
}

std::vector<json> golden(const std::string& name) {
  std::ifstream in(kRoot + "/tests/cli/testdata/" + name);
  EXPECT_TRUE(in) << name;
  return jsonLines(in);
}

// Each record equal to its golden one; a difference is reported as the JSON patch between them.
void expectSameRecords(const std::vector<json>& got, const std::vector<json>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_EQ(got[i], want[i]) << "record " << i << " differs: " << json::diff(want[i], got[i]);
}

TEST(GoldenRecords, TheScriptedHoldsGiveTheirRecords) {
  std::vector<std::string> scenarios;
  for (const auto& entry : fs::directory_iterator(kRoot + "/experiments/hold"))
    if (entry.path().extension() == ".yaml") scenarios.push_back(entry.path().string());
  std::sort(scenarios.begin(), scenarios.end());
  std::vector<json> got;
  for (const std::string& s : scenarios) {
    int status = 0;
    std::istringstream out(runProgram("hold " + s, &status));
    ASSERT_EQ(status, 0) << s;
    for (json& j : jsonLines(out)) got.push_back(j);
  }
  expectSameRecords(got, golden("holds.jsonl"));
}

// The robot's records run a network, whose floats round one way on AVX-512 and another on AVX2
// (the scripted holds, physics alone, are the same on both): one file per class of CPU. A machine
// whose class has no file runs with its vector instructions capped at AVX2 (oneDNN's and ATen's
// own switches, which reproduce the AVX2 records exactly), so that it checks the AVX2 ones.
std::string robotRecords() {
  const std::string own = "ycb_per_arm_seed1." + orangesim::orange::cpuVectorClass() + ".jsonl";
  if (fs::exists(kRoot + "/tests/cli/testdata/" + own)) return own;
  setenv("ONEDNN_MAX_CPU_ISA", "AVX2", 1);
  setenv("DNNL_MAX_CPU_ISA", "AVX2", 1);
  setenv("ATEN_CPU_CAPABILITY", "avx2", 1);
  return "ycb_per_arm_seed1.avx2.jsonl";
}

TEST(GoldenRecords, TheRobotExperimentOnSeedOneGivesItsRecords) {
  const std::string records = robotRecords();
  orangesim::testing::TempDir dir;
  const std::string out = dir / "ycb";
  int status = 0;
  runProgram(
      "run " + kRoot + "/experiments/ycb_per_arm.yaml --seed 1 --jobs 2 --no-images --out " + out,
      &status);
  ASSERT_EQ(status, 0);
  std::ifstream in(out + "/trials.jsonl");
  std::vector<json> got = jsonLines(in);
  // Workers finish in any order.
  auto key = [](const json& j) {
    return std::make_tuple(j.at("arm").get<std::string>(), j.at("object").get<std::string>(),
                           j.at("trial").get<int>());
  };
  std::sort(got.begin(), got.end(), [&](const json& a, const json& b) { return key(a) < key(b); });
  expectSameRecords(got, golden(records));
}

}  // namespace
