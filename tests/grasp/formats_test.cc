#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/cornell.h"
#include "grasp/dataset.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"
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

TEST(Dataset, WalksJacquardLayoutAndDetectsFormat) {
  TempDir dir;
  cv::Mat depth(64, 48, CV_32F, cv::Scalar(0.5f));
  for (const std::string obj : {"b2", "a1"}) {
    for (int i = 0; i < 2; ++i) {
      const std::string stem = dir / (obj + "/" + std::to_string(i) + "_" + obj);
      std::filesystem::create_directories(dir.path() / obj);
      writeJacquardGrasps(stem + "_grasps.txt", {{{10, 10}, 0, 20, 5}});
      writeDepthTiff(stem + "_perfect_depth.tiff", depth);
    }
  }
  const Dataset d = Dataset::open(dir.path().string());
  EXPECT_EQ(d.format(), DatasetFormat::kJacquard);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d.samples()[0].name, "0_a1");
  EXPECT_EQ(d.samples()[0].object, "a1");
  EXPECT_EQ(d.samples()[3].name, "1_b2");
  EXPECT_EQ(d.find("1_a1"), 1);
  EXPECT_EQ(d.find("nope"), -1);
  EXPECT_EQ(d.imageSize(0), cv::Size(48, 64));
  EXPECT_NEAR(d.depth(2).at<float>(5, 5), 0.5f, 1e-7);
  EXPECT_TRUE(d.samples()[0].rgb.empty());
}

TEST(Dataset, CornellLayoutAndClearErrors) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "01");
  writeCornellGrasps(dir / "01/pcd0100cpos.txt", {{{240, 320}, 0, 50, 20}});
  const Dataset d = Dataset::open(dir.path().string());
  EXPECT_EQ(d.format(), DatasetFormat::kCornell);
  EXPECT_EQ(d.samples()[0].name, "pcd0100");
  EXPECT_EQ(d.imageSize(0), cv::Size(640, 480));
  EXPECT_THAT(errorOf([&] { d.depth(0); }), HasSubstr("has no depth image"));
  EXPECT_THAT(errorOf([&] { Dataset::open(dir / "missing"); }), HasSubstr("does not exist"));
  TempDir empty;
  EXPECT_THAT(errorOf([&] { Dataset::open(empty.path().string()); }), HasSubstr("no Jacquard"));
  EXPECT_THAT(errorOf([&] { Dataset::open(dir.path().string(), DatasetFormat::kJacquard); }),
              HasSubstr("no jacquard annotation files"));
}

TEST(ImageIo, SizesFromHeadersAndDepthChecks) {
  TempDir dir;
  writeDepthTiff(dir / "d.tiff", cv::Mat(30, 70, CV_32F, cv::Scalar(1.0f)));
  writeImage(dir / "m.png", cv::Mat(31, 71, CV_8U, cv::Scalar(255)));
  EXPECT_EQ(readImageSize(dir / "d.tiff"), cv::Size(70, 30));
  EXPECT_EQ(readImageSize(dir / "m.png"), cv::Size(71, 31));
  writeImage(dir / "rgb.png", cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THAT(errorOf([&] { readDepth(dir / "rgb.png"); }), HasSubstr("3 channels"));
  writeImage(dir / "mm.png", cv::Mat(10, 10, CV_16U, cv::Scalar(1250)));
  EXPECT_NEAR(readDepth(dir / "mm.png").at<float>(3, 3), 1.25f, 1e-6);
  writeFile(dir / "junk.tiff", "not an image");
  EXPECT_THAT(errorOf([&] { readDepth(dir / "junk.tiff"); }), HasSubstr("junk.tiff: cannot read"));
  EXPECT_THAT(errorOf([&] { readImageSize(dir / "absent.png"); }), HasSubstr("cannot open"));
}

// libtiff's floating-point predictor rewrites the rows it is handed: the writer must not let it
// rewrite the caller's image (a dataset generator goes on using the depth it has just written).
TEST(ImageIo, WritingADepthLeavesTheImageAsItWas) {
  TempDir dir;
  cv::Mat depth(20, 30, CV_32F);
  cv::randu(depth, 0.4, 1.2);
  const cv::Mat before = depth.clone();
  writeDepthTiff(dir / "d.tiff", depth);
  EXPECT_EQ(cv::norm(depth, before, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(readDepth(dir / "d.tiff"), before, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace orangesim::grasp
