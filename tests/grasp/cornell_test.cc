// Cornell files: rectangles and point clouds read back, NaN rectangles skipped and counted, bad
// lines named.
#include "grasp/cornell.h"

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

TEST(CornellFile, WrittenReadBackAndScored) {
  TempDir dir;
  const std::vector<GraspRect> rects{{{240, 320}, 30 * kDeg, 50, 20},
                                     {{200, 300}, -80 * kDeg, 40, 15}};
  const std::string path = dir / "pcd0100cpos.txt";
  writeCornellGrasps(path, rects);
  const CornellGrasps back = readCornellGrasps(path);
  ASSERT_EQ(back.rects.size(), 2u);
  EXPECT_EQ(back.skipped_nan, 0);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(bestMatch(rects[i], back.rects).best_iou, 1.0, 1e-9);
}

TEST(CornellFile, NanRectanglesAreSkippedAndCounted) {
  TempDir dir;
  const std::string path = dir / "pcd0101cpos.txt";
  writeFile(path,
            "10 10\n60 10\n60 30\n10 30\nNaN NaN\nNaN NaN\n1 2\n3 4\n100 100\n150 100\n150 "
            "120\n100 120\n");
  const CornellGrasps g = readCornellGrasps(path);
  EXPECT_EQ(g.rects.size(), 2u);
  EXPECT_EQ(g.skipped_nan, 1);
  EXPECT_NEAR(g.rects[0].opening, 50, 1e-12);
  EXPECT_NEAR(g.rects[0].jaw, 20, 1e-12);
  EXPECT_NEAR(g.rects[0].center.row, 20, 1e-12);
}

TEST(CornellFile, BadCornersNameFileAndLine) {
  TempDir dir;
  const std::string path = dir / "pcd0102cpos.txt";
  writeFile(path, "10 10\n60 10\n60 oops\n10 30\n");
  EXPECT_THAT(errorOf([&] { readCornellGrasps(path); }),
              HasSubstr("pcd0102cpos.txt:3: expected a corner"));
  writeFile(path, "10 10\n60 10\n60 30\n10 30\n1 1\n2 2\n");
  EXPECT_THAT(errorOf([&] { readCornellGrasps(path); }),
              HasSubstr(":5: rectangle has only 2 of 4 corners"));
}

// The Jacquard reader's checks, shared: an infinite corner or a rectangle collapsed to a point
// or a line is an error at the rectangle's first line (NaN stays Cornell's "left out").
TEST(CornellFile, InfiniteOrCollapsedRectanglesAreRefusedAsJacquardsAre) {
  TempDir dir;
  const std::string path = dir / "pcd0102cpos.txt";
  writeFile(path, "10 10\n60 10\n60 30\n10 30\n5 5\ninf 5\n9 9\n5 9\n");
  EXPECT_THAT(errorOf([&] { readCornellGrasps(path); }),
              HasSubstr("pcd0102cpos.txt:5: the rectangle is not finite"));
  writeFile(path, "7 7\n7 7\n7 7\n7 7\n");
  EXPECT_THAT(errorOf([&] { readCornellGrasps(path); }),
              HasSubstr(":1: the rectangle is collapsed"));
  writeFile(path, "10 10\n60 10\n60 10\n10 10\n");  // no jaw: a line
  EXPECT_THAT(errorOf([&] { readCornellGrasps(path); }),
              HasSubstr(":1: the rectangle is collapsed"));
}

TEST(CornellPointCloud, DepthRoundTripAndInpainting) {
  TempDir dir;
  cv::Mat depth(kCornellRows, kCornellCols, CV_32F, cv::Scalar(0.7f));
  depth(cv::Rect(300, 200, 40, 30)) = 0.62f;
  depth.at<float>(100, 100) = 0;  // a hole
  const std::string path = dir / "pcd0100.txt";
  writeCornellPointCloud(path, depth);
  const cv::Mat back = readCornellPointCloudDepth(path);
  EXPECT_NEAR(back.at<float>(210, 310), 0.62f, 1e-5);
  EXPECT_NEAR(back.at<float>(0, 0), 0.7f, 1e-5);
  EXPECT_EQ(back.at<float>(100, 100), 0.0f);
  const cv::Mat filled = inpaintDepth(back);
  EXPECT_NEAR(filled.at<float>(100, 100), 0.7f, 1e-3);
  EXPECT_NEAR(filled.at<float>(210, 310), 0.62f, 1e-4);
}

TEST(CornellPointCloud, BadPointsNameTheLine) {
  TempDir dir;
  const std::string path = dir / "pcd0103.txt";
  writeFile(path,
            "VERSION .7\nFIELDS x y z rgb index\nSIZE 4 4 4 4 4\n1 2 3 0 5\n1 2 3 0 999999999\n");
  EXPECT_THAT(errorOf([&] { readCornellPointCloudDepth(path); }),
              HasSubstr("pcd0103.txt:5: point index"));
  writeFile(path, "1 2 3 0 5\n1 zz 3 0 6\n");
  EXPECT_THAT(errorOf([&] { readCornellPointCloudDepth(path); }),
              HasSubstr(":2: point coordinate 'zz'"));
}

}  // namespace
}  // namespace orangesim::grasp
