#include "sweep/sweep_run.h"

#include <filesystem>
#include <fstream>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/jsonl.h"
#include "sweep/sweep_report.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::sweep {
namespace {

using nlohmann::json;
using orangesim::testing::errorOf;
using orangesim::testing::readFile;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// Two gripper holds at two frictions, two jittered trials each, held 1 s: 8 holds in about a
// second.
Sweep smallHoldSweep(const TempDir& dir, const std::string& axis = "object_friction") {
  writeFile(dir / "hold.yaml",
            "name: small\n"
            "holds: [" +
                kRoot + "/experiments/hold/foam_brick_gripper.yaml, " + kRoot +
                "/experiments/hold/mug_gripper.yaml]\n"
                "trials: 2\njitter: 0.004\nseeds: per_point\nset: {judge.hold_time: 1}\n"
                "axes:\n  - {key: " +
                axis + ", values: [0.005, 0.8]}\n");
  return loadSweep(dir / "hold.yaml");
}

SweepRunOptions into(const std::string& out, Shard shard = {}, int jobs = 1) {
  SweepRunOptions o;
  o.out = out;
  o.shard = shard;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

// The folder's records by trial, their timings left out.
std::map<std::string, json> recordsOf(const std::string& folder) {
  std::map<std::string, json> out;
  for (json r : readJsonLines(folder + "/trials.jsonl")) {
    r["record"].erase("wall_time_s");
    out[trialKey(r)] = r;
  }
  return out;
}

TEST(SweepShard, ParsesKOfN) {
  EXPECT_EQ(parseShard("2/4").index, 2);
  EXPECT_EQ(parseShard("2/4").count, 4);
  for (const char* bad : {"0/2", "3/2", "1", "1/0", "a/b", "1/2x"})
    EXPECT_THAT(errorOf([&] { parseShard(bad); }), HasSubstr("expected K/N")) << bad;
}

TEST(SweepRun, ShardsMergedEqualTheWholeSweepAndSeedsDoNotDependOnTheShard) {
  TempDir dir;
  const Sweep s = smallHoldSweep(dir);
  runSweep(s, kRoot, into(dir / "whole"), {});
  runSweep(s, kRoot, into(dir / "a", {1, 2}), {});
  runSweep(s, kRoot, into(dir / "b", {2, 2}, 2), {});
  EXPECT_EQ(recordsOf(dir / "a").size(), 4u);
  mergeSweeps({dir / "a", dir / "b"}, dir / "merged");
  const auto whole = recordsOf(dir / "whole"), merged = recordsOf(dir / "merged");
  ASSERT_EQ(whole.size(), 8u);
  EXPECT_EQ(merged, whole);
  // Per-point seeds: the two points differ, and so do their trials' jittered grasps.
  EXPECT_NE(whole.at("p0/foam_brick_gripper/left/0").at("seed"),
            whole.at("p1/foam_brick_gripper/left/0").at("seed"));
  EXPECT_NE(whole.at("p0/foam_brick_gripper/left/0")["record"]["grasp_offset_m"],
            whole.at("p0/foam_brick_gripper/left/1")["record"]["grasp_offset_m"]);
  // Friction matters: the brick slips at 0.005 (Coulomb: it needs 0.009 under 32 N of grip) and
  // holds at 0.8.
  EXPECT_FALSE(whole.at("p0/foam_brick_gripper/left/0").at("success").get<bool>());
  EXPECT_TRUE(whole.at("p1/foam_brick_gripper/left/0").at("success").get<bool>());
}

TEST(SweepRun, ResumesAfterAStopWithNothingLostOrTwice) {
  TempDir dir;
  const Sweep s = smallHoldSweep(dir);
  runSweep(s, kRoot, into(dir / "whole"), {});
  // A sweep stopped after three trials, in the middle of writing its fourth.
  std::filesystem::create_directories(dir / "stopped");
  std::filesystem::copy_file(dir / "whole/sweep.json", dir / "stopped/sweep.json");
  std::ifstream in(dir / "whole/trials.jsonl");
  std::string kept;
  for (int i = 0; i < 3; ++i) {
    std::string line;
    std::getline(in, line);
    kept += line + "\n";
  }
  writeFile(dir / "stopped/trials.jsonl", kept + "{\"point\": 1, \"ca");
  EXPECT_THAT(errorOf([&] { runSweep(s, kRoot, into(dir / "stopped"), {}); }),
              HasSubstr("pass --resume"));
  SweepRunOptions o = into(dir / "stopped");
  o.resume = true;
  const SweepRunSummary r = runSweep(s, kRoot, o, {});
  EXPECT_EQ(r.resumed, 3);
  EXPECT_EQ(r.ran, 5);
  EXPECT_EQ(recordsOf(dir / "stopped"), recordsOf(dir / "whole"));
  // Another sweep in the same folder is refused.
  EXPECT_THAT(errorOf([&] { runSweep(smallHoldSweep(dir, "effector_friction"), kRoot, o, {}); }),
              HasSubstr("sweep.json: made by another sweep: digest is"));
}

TEST(SweepRun, APointWhoseScenarioDoesNotReadFailsBeforeAnyTrial) {
  TempDir dir;
  const Sweep s = smallHoldSweep(dir, "physics.solver_iteratons");
  EXPECT_THAT(errorOf([&] { runSweep(s, kRoot, into(dir / "out"), {}); }),
              HasSubstr("point 0 (physics.solver_iteratons=0.005): --set unknown key "
                        "'physics.solver_iteratons' (did you mean 'physics.solver_iterations'?"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/trials.jsonl"));
}

// A morphology axis: each point's gripper is a URDF of its own under OUT/variants/, and the
// physics sees it: pads opening 1 cm cannot take the 5 cm mug, as the shipped 4.5 cm stroke does.
TEST(SweepRun, AMorphologyAxisRunsEachPointOnItsOwnVariant) {
  TempDir dir;
  writeFile(dir / "stroke.yaml",
            "name: stroke\nholds: [" + kRoot +
                "/experiments/hold/mug_gripper.yaml]\ntrials: 1\n"
                "set: {judge.hold_time: 1}\naxes:\n"
                "  - {key: morphology.gripper.stroke, values: [0.01, 0.045]}\n");
  runSweep(loadSweep(dir / "stroke.yaml"), kRoot, into(dir / "out"), {});
  const auto records = recordsOf(dir / "out");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_FALSE(records.at("p0/mug_gripper/left/0").at("success").get<bool>());
  EXPECT_TRUE(records.at("p1/mug_gripper/left/0").at("success").get<bool>());
  int variants = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "out/variants"))
    variants += e.path().extension() == ".urdf";
  EXPECT_EQ(variants, 2);  // both strokes are written (0.045 names the shipped value, exactly)
}

TEST(SweepMerge, RefusesAMissingOrDuplicatedTrial) {
  TempDir dir;
  const Sweep s = smallHoldSweep(dir);
  runSweep(s, kRoot, into(dir / "a", {1, 2}), {});
  runSweep(s, kRoot, into(dir / "b", {2, 2}), {});
  EXPECT_THAT(errorOf([&] { mergeSweeps({dir / "a"}, dir / "m"); }),
              HasSubstr("4 trials are missing"));
  EXPECT_THAT(errorOf([&] {
                mergeSweeps({dir / "a", dir / "b", dir / "a"}, dir / "m");
              }),
              HasSubstr("is in both"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m/trials.jsonl"));
  EXPECT_THAT(errorOf([&] {
                mergeSweeps({dir / "a", dir / "b"}, dir / "a");
              }),
              HasSubstr("is one of the shards"));
}

}  // namespace
}  // namespace orangesim::sweep
