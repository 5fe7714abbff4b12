// The image-to-map view: points and rectangles round-trip, the largest centred square by
// default, a crop moved inside the image, and a crop larger than the image an error.
#include "grasp/view.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace orangesim::grasp {
namespace {

TEST(ImageView, PointsAndRectanglesRoundTrip) {
  const ImageView v = ImageView::fit({640, 480}, 320);
  EXPECT_DOUBLE_EQ(v.left, 80);  // the centred 480 square
  EXPECT_DOUBLE_EQ(v.top, 0);
  EXPECT_DOUBLE_EQ(v.scale, 320.0 / 480.0);
  const ImagePoint p{100, 200};
  const ImagePoint back = v.toImage(v.toMap(p));
  EXPECT_NEAR(back.row, 100, 1e-9);
  EXPECT_NEAR(back.col, 200, 1e-9);
  GraspRect g;
  g.center = {240, 320};
  g.opening = 60;
  g.jaw = 12;
  g.angle = 0.4;
  const GraspRect m = v.toMap(g);
  EXPECT_NEAR(m.opening, 40, 1e-9);
  EXPECT_DOUBLE_EQ(m.angle, 0.4);  // a uniform scale keeps angles
  EXPECT_NEAR(v.toImage(m).jaw, 12, 1e-9);
}

TEST(ImageView, CropsAreMovedInsideAndApplied) {
  const ImageView v = ImageView::fit({640, 480}, 100, 200, {10, 630});  // near the top right
  EXPECT_DOUBLE_EQ(v.top, 0);
  EXPECT_DOUBLE_EQ(v.left, 440);
  const cv::Mat image(480, 640, CV_32F, cv::Scalar(2.0f));
  const cv::Mat map = v.apply(image);
  EXPECT_EQ(map.rows, 100);
  EXPECT_EQ(map.cols, 100);
  EXPECT_FLOAT_EQ(map.at<float>(50, 50), 2.0f);
  EXPECT_THROW(ImageView::fit({640, 480}, 100, 500), Error);
}

}  // namespace
}  // namespace orangesim::grasp
