// Depth images prepared for the network: the crop's mapping back to camera pixels, holes filled,
// values centred and clipped.
#include "orange/preprocess.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "testutil/error_of.h"

namespace orangesim::orange {
namespace {

TEST(PrepareDepth, CropMapsBackToTheCameraPixel) {
  // A 480 x 640 camera image of a 1 m wall with a 0.3 m deep step around (row 300, col 400).
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(390, 290, 21, 21)).setTo(0.7f);
  const NetworkInput in = prepareDepth(depth, 200, 400);
  ASSERT_EQ(in.depth.rows, 200);
  EXPECT_DOUBLE_EQ(in.view.scale, 0.5);  // network pixels per camera pixel
  EXPECT_DOUBLE_EQ(in.view.top, 40);
  EXPECT_DOUBLE_EQ(in.view.left, 120);
  // The step is the lowest part of the network's image; its centre maps back to where it is.
  double lo;
  cv::minMaxLoc(in.depth, &lo);
  cv::Moments m = cv::moments(in.depth < lo + 1e-4, true);
  const grasp::ImagePoint at = in.view.toImage(grasp::ImagePoint{m.m01 / m.m00, m.m10 / m.m00});
  EXPECT_NEAR(at.col, 400, 1.0);
  EXPECT_NEAR(at.row, 300, 1.0);
}

TEST(PrepareDepth, HolesAreFilledAndValuesCentredAndClipped) {
  cv::Mat depth(100, 100, CV_32F, cv::Scalar(0.8f));
  depth(cv::Rect(40, 40, 10, 10)).setTo(std::nanf(""));
  depth(cv::Rect(10, 10, 5, 5)).setTo(0.0f);
  depth(cv::Rect(80, 80, 5, 5)).setTo(5.0f);  // 4.2 m above the mean: clipped to 1
  const NetworkInput in = prepareDepth(depth, 64);
  double lo, hi;
  cv::minMaxLoc(in.depth, &lo, &hi);
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_DOUBLE_EQ(hi, 1.0);
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) ASSERT_TRUE(std::isfinite(in.depth.at<float>(r, c)));
  // The filled hole reads like the wall around it (0.8 m: a little below the mean).
  EXPECT_NEAR(in.depth.at<float>(28, 28), in.depth.at<float>(5, 40), 1e-3);
}

TEST(PrepareDepth, BadImagesAreErrors) {
  EXPECT_THAT(testing::errorOf([] { prepareDepth(cv::Mat()); }), ::testing::HasSubstr("empty"));
  EXPECT_THAT(testing::errorOf([] { prepareDepth(cv::Mat(10, 10, CV_8U, cv::Scalar(1))); }),
              ::testing::HasSubstr("one float channel"));
  EXPECT_THAT(
      testing::errorOf([] { prepareDepth(cv::Mat(100, 50, CV_32F, cv::Scalar(1)), 32, 201); }),
      ::testing::HasSubstr("does not fit"));
  EXPECT_THAT(testing::errorOf([] { prepareDepth(cv::Mat(20, 20, CV_32F, cv::Scalar(0)), 16); }),
              ::testing::HasSubstr("no pixel in the crop has a depth"));
}

// Whether the crop prepareDepth takes sees anything: a depth outside the crop does not count,
// one pixel inside does; an image prepareDepth refuses for another reason says yes (its error
// is prepareDepth's to give).
TEST(CropSeesDepth, OnlyDepthInsideTheCropCounts) {
  cv::Mat depth(100, 200, CV_32F, cv::Scalar(0.0f));
  depth.at<float>(5, 5) = 0.8f;  // outside the centred 60 px
  EXPECT_FALSE(cropSeesDepth(depth, 60));
  EXPECT_FALSE(cropSeesDepth(depth, 0));  // the centred 100 px square: columns 50 to 149
  depth.at<float>(50, 100) = 0.8f;
  EXPECT_TRUE(cropSeesDepth(depth, 60));
  EXPECT_TRUE(cropSeesDepth(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), 0));
}

// A crop larger than the image reaches past its edges, which repeat outwards; its view still maps
// a network pixel back to its camera pixel.
TEST(PrepareDepth, ACropBeyondTheImageRepeatsItsEdges) {
  cv::Mat depth(100, 160, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(70, 40, 20, 20)).setTo(0.8f);  // a step at the image's middle
  const NetworkInput in = prepareDepth(depth, 100, 200);
  EXPECT_DOUBLE_EQ(in.view.left, -20);
  EXPECT_DOUBLE_EQ(in.view.top, -50);
  EXPECT_DOUBLE_EQ(in.view.scale, 0.5);
  // The corners repeat the image's border: the wall's value, as in its middle rows.
  EXPECT_FLOAT_EQ(in.depth.at<float>(0, 0), in.depth.at<float>(10, 50));
  double lo;
  cv::minMaxLoc(in.depth, &lo);
  const cv::Moments m = cv::moments(in.depth < lo + 1e-4, true);
  const grasp::ImagePoint at = in.view.toImage(grasp::ImagePoint{m.m01 / m.m00, m.m10 / m.m00});
  EXPECT_NEAR(at.col, 80, 1.0);
  EXPECT_NEAR(at.row, 50, 1.0);
  EXPECT_TRUE(cropSeesDepth(depth, 200));
  EXPECT_FALSE(cropSeesDepth(cv::Mat(100, 160, CV_32F, cv::Scalar(0.0f)), 200));
}

// A metric crop: the extent at the median depth of the image's middle, through the camera's
// focal length, in even pixels; the middle's depth, not the rim's, decides it.
TEST(MetricCrop, IsTheExtentAtTheMiddlesDepth) {
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(2.0f));
  depth(cv::Rect(280, 200, 80, 80)).setTo(0.5f);  // the object in the middle, at 0.5 m
  EXPECT_EQ(metricCrop(depth, 0.2, 500), 200);    // 0.2 m * 500 px / 0.5 m
  EXPECT_EQ(metricCrop(depth, 0.2, 501), 200);    // 200.4: even
  EXPECT_EQ(metricCrop(depth, 0.2, 1000), 400);   // twice the focal length, twice the pixels
  cv::Mat hole = depth.clone();
  hole(cv::Rect(260, 180, 120, 120)).setTo(0.0f);  // nothing in the middle: the whole image's
  EXPECT_EQ(metricCrop(hole, 0.2, 500), 50);
  EXPECT_EQ(metricCrop(depth, 0.001, 500), 8);
  EXPECT_THAT(testing::errorOf([&] { metricCrop(depth, 0.2, 0); }),
              ::testing::HasSubstr("focal length"));
  EXPECT_THAT(testing::errorOf([] { metricCrop(cv::Mat(8, 8, CV_32F, cv::Scalar(0)), 0.2, 500); }),
              ::testing::HasSubstr("no pixel has a depth"));
}

}  // namespace
}  // namespace orangesim::orange
