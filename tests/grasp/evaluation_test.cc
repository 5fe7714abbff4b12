#include "grasp/evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/jacquard.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
constexpr double kDeg = kPi / 180.0;

class EvaluationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "data/a");
    writeJacquardGrasps(dir_ / "data/a/0_a_grasps.txt", {{{100, 100}, 0, 60, 20}});
    writeJacquardGrasps(dir_ / "data/a/1_a_grasps.txt", {{{200, 200}, 45 * kDeg, 60, 20}});
  }
  Dataset dataset() const { return Dataset::open((dir_.path() / "data").string()); }
  TempDir dir_;
};

TEST_F(EvaluationTest, ListFileOfPredictions) {
  writeFile(dir_ / "pred.txt",
            "# name x;y;theta;opening;jaw\n0_a 100;100;0;60;20\n0_a 1;1;0;5;5\n1_a "
            "200;200;0;60;20\nzz 1;1;1;1;1\n");
  const auto r =
      evaluatePredictions(dataset(), readPredictions(dir_ / "pred.txt"), {}, HitRule::kStrict, 0.9);
  EXPECT_EQ(r.accuracy.images, 2);
  EXPECT_EQ(r.accuracy.hits[0], 1);  // 1_a is 45 degrees off: no match
  EXPECT_EQ(r.hits_at_custom, 1);
  EXPECT_EQ(r.extra, 1u);
  ASSERT_EQ(r.unknown.size(), 1u);
  EXPECT_EQ(r.unknown[0], "zz");
  EXPECT_EQ(perImageCsv(r),
            "image,best_iou,angle_diff_deg\n0_a,1.000000,0.0000\n1_a,0.000000,45.0000\n");
}

TEST_F(EvaluationTest, FolderOfJacquardFilesAndMissingImages) {
  std::filesystem::create_directories(dir_.path() / "pred");
  writeJacquardGrasps(dir_ / "pred/1_a_grasps.txt", {{{205, 200}, 40 * kDeg, 60, 20}});
  const auto r = evaluatePredictions(dataset(), readPredictions((dir_.path() / "pred").string()),
                                     {}, HitRule::kStrict, 0.25);
  EXPECT_EQ(r.missing, 1u);
  EXPECT_EQ(r.accuracy.hits[0], 1);
  EXPECT_THAT(perImageCsv(r), ::testing::HasSubstr("0_a,0,\n"));
}

TEST_F(EvaluationTest, MalformedPredictionsNameTheLine) {
  writeFile(dir_ / "pred.txt", "0_a 100;100;0;60;20\n0_a\n");
  try {
    readPredictions(dir_ / "pred.txt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pred.txt:2:"));
  }
}

}  // namespace
}  // namespace orangesim::grasp
