// Image files: sizes read from headers, depth checks, writing leaves the image as it was.
#include "grasp/image_io.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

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
