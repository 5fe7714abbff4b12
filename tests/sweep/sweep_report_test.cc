#include "sweep/sweep_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sweep/sweep_run.h"
#include "testutil/temp_dir.h"

namespace orangesim::sweep {
namespace {

using orangesim::testing::readFile;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

TEST(SweepReport, WilsonIntervalsMatchTheTextbook) {
  const auto [lo, hi] = wilsonInterval(8, 10);  // Wilson (1927): 0.490 to 0.943
  EXPECT_NEAR(lo, 0.4902, 1e-4);
  EXPECT_NEAR(hi, 0.9433, 1e-4);
  EXPECT_NEAR(wilsonInterval(0, 5).first, 0.0, 1e-12);
  EXPECT_NEAR(wilsonInterval(0, 5).second, 0.4345, 1e-4);
  EXPECT_EQ(wilsonInterval(0, 0), std::make_pair(0.0, 1.0));
}

TEST(SweepReport, TablesGiveEachPointArmAndObjectWithTheOutcomeMix) {
  TempDir dir;
  writeFile(dir / "hold.yaml",
            "name: small\n"
            "holds: [" +
                kRoot + "/experiments/hold/foam_brick_gripper.yaml, " + kRoot +
                "/experiments/hold/mug_gripper.yaml]\n"
                "trials: 2\njitter: 0.004\nset: {judge.hold_time: 1}\n"
                "axes:\n  - {key: object_friction, values: [0.005, 0.8]}\n");
  SweepRunOptions o;
  o.out = dir / "out";
  o.progress = false;
  runSweep(loadSweep(dir / "hold.yaml"), kRoot, o, {});
  const std::string md = writeSweepReport(dir / "out");
  EXPECT_THAT(md, HasSubstr("8 of 8 trials (2 points, 2 trials a point"));
  EXPECT_THAT(md, HasSubstr("| 1 | 0.8 | 4/4 (51-100 %) | held 4 |"));
  const std::string csv = readFile(dir / "out/report.csv");
  EXPECT_THAT(csv, HasSubstr("point,object_friction,arm,case,trials,held,rate,wilson_low,"
                             "wilson_high,mean_epsilon,mean_pull_n\n"));
  EXPECT_THAT(csv, HasSubstr("1,0.8,left,all,4,4,1.0000,0.5101,1.0000,0."));
  EXPECT_THAT(csv, HasSubstr("1,0.8,left,mug_gripper,2,2,1.0000,0.3424,1.0000,0."));
  EXPECT_THAT(readFile(dir / "out/outcomes.csv"), HasSubstr("1,0.8,left,held,4\n"));
}

}  // namespace
}  // namespace orangesim::sweep
