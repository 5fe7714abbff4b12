// docs/SETTINGS.md is the ranges' documentation and their specification: for every row of its
// tables, a value just outside the range (the bound itself where the bound is open), set with
// --set on a shipped scenario, is refused as the file is read, and the message names the key.
#include <cmath>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config.h"
#include "core/error.h"
#include "scenario/experiment_file.h"
#include "scenario/hold_file.h"

namespace orangesim::scenario {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

struct Row {
  std::string section;  // the "## " heading the row is under
  std::string key;
  bool low_open, high_open;
  double low, high;
};

std::vector<Row> documentedRanges() {
  std::ifstream in(kRoot + "/docs/SETTINGS.md");
  const std::regex row(R"(^\| `([a-z_.]+)` \| ([\[(])([-0-9.e]+), ([-0-9.e]+)([\])]) \|)");
  std::vector<Row> rows;
  std::string section;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) section = line.substr(3);
    std::smatch m;
    if (std::regex_search(line, m, row))
      rows.push_back({section, m[1], m[2] == "(", m[5] == ")", std::stod(m[3]), std::stod(m[4])});
  }
  return rows;
}

// What loading the section's shipped file with KEY=VALUE says ("" when it loads).
std::string loadError(const std::string& section, const std::string& key, double value) {
  const std::vector<ConfigOverride> set = {parseOverride(fmt::format("{}={}", key, value))};
  try {
    if (section.rfind("Robot experiment", 0) == 0) {
      loadRobotExperiment(kRoot + "/experiments/ycb_per_arm.yaml", kRoot, set);
    } else if (section.rfind("Hold scenario", 0) == 0) {
      loadHoldScenario(kRoot + "/experiments/hold/pear_gripper.yaml", kRoot, set);
    } else {
      parseRobotHoldScenario(
          Config::load(kRoot + "/experiments/hold/chips_can_robot.yaml").withOverrides(set), kRoot);
    }
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SettingsDoc, EveryDocumentedRangeIsEnforcedAtLoadTime) {
  const std::vector<Row> rows = documentedRanges();
  ASSERT_GT(rows.size(), 90u) << "docs/SETTINGS.md's tables were not read";
  for (const Row& r : rows) {
    const double step = r.high - r.low >= 10 ? 1.0 : 0.01 * (r.high - r.low);
    const double below = r.low_open ? r.low : r.low - step;
    const double above = r.high_open ? r.high : r.high + step;
    // Morphology's messages name the key below morphology (gripper.pad_width).
    const std::string named = r.key.rfind("morphology.", 0) == 0 ? r.key.substr(11) : r.key;
    for (double v : {below, above}) {
      const std::string error = loadError(r.section, r.key, v);
      EXPECT_THAT(error, ::testing::HasSubstr(named)) << r.section << ": " << r.key << " = " << v;
    }
    // A value inside the range loads: the middle (whole for a range of counts; the bounds
    // themselves may meet a phase-time limit), or for the pre-grasp one above its minimum.
    double inside = 0.5 * (r.low + r.high);
    if (r.low == std::floor(r.low) && r.high == std::floor(r.high) && r.high - r.low >= 2)
      inside = std::floor(inside);
    if (r.key.find("pregrasp") != std::string::npos) inside = 0.1;
    EXPECT_EQ(loadError(r.section, r.key, inside), "") << r.section << ": " << r.key;
  }
}

}  // namespace
}  // namespace orangesim::scenario
