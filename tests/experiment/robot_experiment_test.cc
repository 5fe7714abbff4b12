// The robot experiment's runner: each trial's line appended to trials.jsonl, a folder that holds
// trials refused without --resume and with another seed, a resumed run that does only what is
// left (a last line cut short by a stop is run again), and the pictures written per trial.
#include "experiment/robot_experiment.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "proposers/recorded.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::experiment {
namespace {

using ::testing::HasSubstr;
const std::string kRoot = ORANGESIM_SOURCE_DIR;

// The pear beyond both arms' reach (experiments/ci/unreachable.yaml): quick trials.
scenario::RobotExperiment unreachable() {
  return scenario::loadRobotExperiment(kRoot + "/experiments/ci/unreachable.yaml", kRoot);
}

ProposerFactory middleGrasp() {
  return [] {
    return std::make_unique<proposers::ScriptedProposer>(
        [](const trial::DepthView& v) {
          grasp::DecodedGrasp g;
          g.rect.center = {v.depth.rows / 2.0, v.depth.cols / 2.0};
          g.rect.opening = 60;
          g.rect.jaw = 10;
          g.score = 1;
          g.bin = 0;
          return std::vector<grasp::DecodedGrasp>{g};
        },
        "the middle");
  };
}

int lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

TEST(RobotExperiment, TrialsAreWrittenAsTheyEndAndResumed) {
  testing::TempDir dir;
  RobotRunOptions o;
  o.out = dir / "run";
  o.progress = false;
  const RobotRunSummary s = runRobotExperiment(unreachable(), kRoot, o, middleGrasp());
  ASSERT_EQ(s.results.size(), 2u);
  EXPECT_EQ(s.resumed, 0);
  EXPECT_EQ(lines(o.out + "/trials.jsonl"), 2);
  EXPECT_TRUE(std::filesystem::exists(
      o.out + "/images/" + trialName("016_pear", scene::Effector::kHand, 0) + "_final.png"));
  EXPECT_EQ(trialName("016_pear", scene::Effector::kGripper, 3), "016_pear_left_3");

  EXPECT_THAT(testing::errorOf([&] { runRobotExperiment(unreachable(), kRoot, o, middleGrasp()); }),
              HasSubstr("--resume"));
  RobotRunOptions other = o;
  other.resume = true;
  other.seed = 9;
  EXPECT_THAT(
      testing::errorOf([&] { runRobotExperiment(unreachable(), kRoot, other, middleGrasp()); }),
      HasSubstr("seed"));

  // A stop cut the last line short: it is dropped and its trial runs again.
  std::string kept;
  {
    std::ifstream in(o.out + "/trials.jsonl");
    std::getline(in, kept);
  }
  std::ofstream(o.out + "/trials.jsonl") << kept << "\n{\"object\": \"016_pe";
  o.resume = true;
  const RobotRunSummary resumed = runRobotExperiment(unreachable(), kRoot, o, middleGrasp());
  EXPECT_EQ(resumed.resumed, 1);
  EXPECT_EQ(resumed.results.size(), 2u);
  EXPECT_EQ(lines(o.out + "/trials.jsonl"), 2);
}

TEST(RobotExperiment, AMalformedLineBeforeTheLastIsAnError) {
  testing::TempDir dir;
  std::filesystem::create_directories(dir / "run");
  std::ofstream(dir / "run/trials.jsonl") << "not json\n{}\n";
  RobotRunOptions o;
  o.out = dir / "run";
  o.resume = true;
  o.progress = false;
  EXPECT_THAT(testing::errorOf([&] { runRobotExperiment(unreachable(), kRoot, o, middleGrasp()); }),
              HasSubstr("trials.jsonl:1: not a JSON record"));
}

}  // namespace
}  // namespace orangesim::experiment
