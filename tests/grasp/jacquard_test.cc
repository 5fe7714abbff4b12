// Jacquard grasps files: written, read back and scored; bad lines name file and line.
#include "grasp/jacquard.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/metric.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;
constexpr double kDeg = kPi / 180.0;

TEST(JacquardFile, WrittenReadBackAndScored) {
  TempDir dir;
  const std::vector<GraspRect> grasps{{{512.5, 300.25}, 15 * kDeg, 120, 20},
                                      {{100, 900}, -70 * kDeg, 80.5, 40}};
  const std::string path = dir / "0_obj_grasps.txt";
  writeJacquardGrasps(path, grasps);
  const auto back = readJacquardGrasps(path);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(back[i].center.row, grasps[i].center.row, 1e-6);
    EXPECT_NEAR(back[i].center.col, grasps[i].center.col, 1e-6);
    EXPECT_NEAR(angleDifference(back[i].angle, grasps[i].angle), 0, 1e-9);
    EXPECT_NEAR(back[i].opening, grasps[i].opening, 1e-6);
    EXPECT_NEAR(back[i].jaw, grasps[i].jaw, 1e-6);
    EXPECT_NEAR(bestMatch(grasps[i], back).best_iou, 1.0, 1e-6);
  }
}

// A zero angle with rounding noise (a sum of angle steps) is written as 0, not -7.3e-13 or -0.
TEST(JacquardFile, AnAngleZeroButForRoundingIsWrittenAsZero) {
  GraspRect g{{20, 30}, -1.27e-14, 12, 4};
  EXPECT_EQ(toJacquardLine(g), "30;20;0;12;4");
  g.angle = 0.0;
  g.angle = -g.angle;  // negative zero
  EXPECT_EQ(toJacquardLine(g), "30;20;0;12;4");
  g.angle = 1e-6;
  EXPECT_NE(toJacquardLine(g), "30;20;0;12;4");
}

TEST(JacquardFile, BadLinesNameFileAndLine) {
  TempDir dir;
  const std::string path = dir / "bad_grasps.txt";
  writeFile(path, "1;2;3;4;5\n\n1;2;x;4;5\n");
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(path); }),
              HasSubstr("bad_grasps.txt:3: field 3 'x'"));
  writeFile(path, "1;2;3;4\n");
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(path); }), HasSubstr(":1: expected 5 fields"));
  writeFile(path, "1;2;3;4;5;6\n");
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(path); }), HasSubstr(":1: expected 5 fields"));
  writeFile(path, "1;2;nan;4;5\n");
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(path); }), HasSubstr("not a finite number"));
  writeFile(path, "1;2;3;0;5\n");
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(path); }), HasSubstr("must be positive"));
  EXPECT_THAT(errorOf([&] { readJacquardGrasps(dir / "missing_grasps.txt"); }),
              HasSubstr("cannot open"));
}

}  // namespace
}  // namespace orangesim::grasp
