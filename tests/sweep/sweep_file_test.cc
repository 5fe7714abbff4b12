#include "sweep/sweep_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::sweep {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

Sweep sweepOf(const TempDir& dir, const std::string& body) {
  writeFile(dir / "s.yaml", "experiment: " + kRoot + "/experiments/ycb_per_arm.yaml\n" + body);
  return loadSweep(dir / "s.yaml");
}

TEST(SweepFile, AGridVariesTheLastAxisFastestAndAppliesTheFixedSettingsFirst) {
  TempDir dir;
  const Sweep s = sweepOf(dir,
                          "set: {camera.noise: false}\n"
                          "axes:\n"
                          "  - {key: object_friction, values: [0.1, 0.5]}\n"
                          "  - {key: hand.max_tension, range: {from: 20, to: 40, count: 3}}\n");
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(describe(s.points[0]), "object_friction=0.1, hand.max_tension=20");
  EXPECT_EQ(describe(s.points[1]), "object_friction=0.1, hand.max_tension=30");
  EXPECT_EQ(describe(s.points[5]), "object_friction=0.5, hand.max_tension=40");
  ASSERT_EQ(s.points[4].overrides.size(), 3u);
  EXPECT_EQ(s.points[4].overrides[0].key, "camera.noise");
  EXPECT_EQ(s.points[4].overrides[0].value, "false");
  EXPECT_EQ(s.points[4].overrides[2].key, "hand.max_tension");
  EXPECT_EQ(s.points[4].overrides[2].value, "30");
}

TEST(SweepFile, ZippedAxesGoSideBySideAndLogRangesAreGeometric) {
  TempDir dir;
  const Sweep s =
      sweepOf(dir,
              "combine: zip\n"
              "axes:\n"
              "  - {key: object_friction, range: {from: 0.1, to: 1.0, count: 3, spacing: log}}\n"
              "  - {key: judge.hold_time, values: [1, 2, 3]}\n");
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(describe(s.points[1]), "object_friction=0.316228, judge.hold_time=2");
  EXPECT_THAT(errorOf([&] {
                sweepOf(dir,
                        "combine: zip\naxes:\n  - {key: a, values: [1, 2]}\n"
                        "  - {key: b, values: [1]}\n");
              }),
              HasSubstr("zipped axes need as many values each"));
}

TEST(SweepFile, RefusesWhatWouldChangeWhichTrialsExist) {
  TempDir dir;
  EXPECT_THAT(errorOf([&] { sweepOf(dir, "axes:\n  - {key: trials, values: [1, 2]}\n"); }),
              HasSubstr("decides which trials exist"));
  EXPECT_THAT(errorOf([&] { sweepOf(dir, "set: {seed: 3}\naxes:\n  - {key: a, values: [1]}\n"); }),
              HasSubstr("decides which trials exist"));
  EXPECT_THAT(errorOf([&] {
                sweepOf(dir, "axes:\n  - {key: a, values: [1]}\n  - {key: a, values: [2]}\n");
              }),
              HasSubstr("swept twice"));
  EXPECT_THAT(
      errorOf([&] { sweepOf(dir, "axes:\n  - {key: a, range: {from: 1, to: 2, count: 1}}\n"); }),
      HasSubstr("at least 2 values"));
  EXPECT_THAT(errorOf([&] { sweepOf(dir, "jitter: 0.01\naxes:\n  - {key: a, values: [1]}\n"); }),
              HasSubstr("only a hold sweep"));
  EXPECT_THAT(errorOf([&] { sweepOf(dir, "axis:\n  - {key: a, values: [1]}\n"); }),
              HasSubstr("did you mean 'axes'?"));
  writeFile(dir / "h.yaml", "holds: [" + kRoot +
                                "/experiments/hold/mug_gripper.yaml]\ntrials: 3\n"
                                "axes:\n  - {key: object_friction, values: [0.1]}\n");
  EXPECT_THAT(errorOf([&] { loadSweep(dir / "h.yaml"); }), HasSubstr("needs jitter"));
}

TEST(SweepFile, CommonSeedsShareTheSweepSeedAndPerPointSeedsDifferByPointOnly) {
  TempDir dir;
  const Sweep common =
      sweepOf(dir, "seed: 7\naxes:\n  - {key: object_friction, values: [0.1, 0.5]}\n");
  EXPECT_EQ(pointSeed(common, 0), 7u);
  EXPECT_EQ(pointSeed(common, 1), 7u);
  const Sweep own = sweepOf(
      dir, "seed: 7\nseeds: per_point\naxes:\n  - {key: object_friction, values: [0.1, 0.5]}\n");
  EXPECT_NE(pointSeed(own, 0), pointSeed(own, 1));
  EXPECT_EQ(pointSeed(own, 1), pointSeed(own, 1));
  const Sweep other = sweepOf(
      dir, "seed: 8\nseeds: per_point\naxes:\n  - {key: object_friction, values: [0.1, 0.5]}\n");
  EXPECT_NE(pointSeed(own, 1), pointSeed(other, 1));
}

}  // namespace
}  // namespace orangesim::sweep
