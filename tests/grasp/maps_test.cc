#include "grasp/maps.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

constexpr double kDeg = kPi / 180.0;

MapOptions smallMaps() {
  MapOptions o;
  o.size = 64;
  o.bins = 3;
  return o;
}

TEST(AngleBin, EdgesOfThreeBins) {
  EXPECT_EQ(angleBin(-90 * kDeg, 3), 0);
  EXPECT_EQ(angleBin(90 * kDeg, 3), 0);  // +90 wraps to -90
  EXPECT_EQ(angleBin(-30.0001 * kDeg, 3), 0);
  EXPECT_EQ(angleBin(-30 * kDeg, 3), 1);
  EXPECT_EQ(angleBin(0, 3), 1);
  EXPECT_EQ(angleBin(29.9999 * kDeg, 3), 1);
  EXPECT_EQ(angleBin(30 * kDeg, 3), 2);
  EXPECT_EQ(angleBin(89.999 * kDeg, 3), 2);
}

TEST(AngleBin, CornerDerivedAnglesAtTheEdgeStayInTheUpperBin) {
  for (double deg : {-30.0, 30.0}) {
    for (double r = 10; r < 200; r += 13.7) {
      const GraspRect g{{r, r * 1.3}, deg * kDeg, 37.3, 11.1};
      EXPECT_EQ(angleBin(GraspRect::fromCorners(g.corners()).angle, 3), deg < 0 ? 1 : 2) << r;
    }
  }
}

TEST(AngleBin, SixBins) {
  EXPECT_EQ(angleBin(-61 * kDeg, 6), 0);
  EXPECT_EQ(angleBin(-60 * kDeg, 6), 1);
  EXPECT_EQ(angleBin(59 * kDeg, 6), 4);
  EXPECT_EQ(angleBin(60 * kDeg, 6), 5);
}

TEST(OrangeMaps, SoftQualityIsOneAtTheCentreAndPointNineOnTheFlatPart) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  // Opening 30 -> shrunken box 10 wide along columns; jaw 20 along rows; centre on a pixel.
  builder.buildOrange({GraspRect{{32, 32}, 0.0, 30, 20}}, m);
  const cv::Mat& q = m.quality[1];
  EXPECT_FLOAT_EQ(q.at<float>(32, 32), 1.0f);
  EXPECT_FLOAT_EQ(q.at<float>(42, 32), 0.9f);  // edge of the jaw: v = 1
  EXPECT_FLOAT_EQ(q.at<float>(32, 37), 0.9f);  // edge of the shrunken opening: u = 1
  EXPECT_GT(q.at<float>(32, 33), 0.9f);
  EXPECT_LT(q.at<float>(32, 33), 1.0f);
  EXPECT_FLOAT_EQ(q.at<float>(32, 38), 0.0f);  // outside the shrunken box
  EXPECT_FLOAT_EQ(q.at<float>(43, 32), 0.0f);
  // Shrunken box: 11 columns x 21 rows of pixels, all in bin 1 (0 degrees), Graspability too.
  EXPECT_EQ(cv::countNonZero(m.occupancy[1]), 11 * 21);
  EXPECT_EQ(cv::countNonZero(m.graspability), 11 * 21);
  EXPECT_EQ(cv::countNonZero(m.occupancy[0]) + cv::countNonZero(m.occupancy[2]), 0);
}

TEST(OrangeMaps, BinaryQualityOption) {
  MapOptions o = smallMaps();
  o.soft_quality = false;
  MapBuilder builder(o);
  OrangeMaps m;
  builder.buildOrange({GraspRect{{32, 32}, 0.0, 30, 20}}, m);
  EXPECT_FLOAT_EQ(m.quality[1].at<float>(42, 32), 1.0f);
  EXPECT_FLOAT_EQ(m.quality[1].at<float>(32, 32), 1.0f);
}

TEST(OrangeMaps, SmallerAngleWinsWhateverTheOrder) {
  MapBuilder builder(smallMaps());
  const GraspRect zero{{32, 32}, 0.0, 30, 20};
  const GraspRect ten{{32, 32}, 10 * kDeg, 30, 20};
  for (const auto& rects : {std::vector<GraspRect>{zero, ten}, std::vector<GraspRect>{ten, zero}}) {
    OrangeMaps m;
    builder.buildOrange(rects, m);
    EXPECT_NEAR(m.cos2[1].at<float>(32, 32), 1.0, 1e-6);
    EXPECT_NEAR(m.sin2[1].at<float>(32, 32), 0.0, 1e-6);
  }
  const GraspRect minus{{32, 32}, -20 * kDeg, 30, 20};
  for (const auto& rects :
       {std::vector<GraspRect>{ten, minus}, std::vector<GraspRect>{minus, ten}}) {
    OrangeMaps m;
    builder.buildOrange(rects, m);
    EXPECT_NEAR(m.sin2[1].at<float>(32, 32), std::sin(-40 * kDeg), 1e-6);
  }
}

TEST(OrangeMaps, ZeroAngleQuirkIsOrderDependentOnlyWhenAskedFor) {
  MapOptions o = smallMaps();
  o.compat_zero_angle_is_empty = true;
  MapBuilder builder(o);
  const GraspRect zero{{32, 32}, 0.0, 30, 20};
  const GraspRect ten{{32, 32}, 10 * kDeg, 30, 20};
  OrangeMaps a, b;
  builder.buildOrange({zero, ten}, a);  // reference keeps 10 degrees
  builder.buildOrange({ten, zero}, b);  // reference keeps 0 degrees
  EXPECT_NEAR(a.sin2[1].at<float>(32, 32), std::sin(20 * kDeg), 1e-6);
  EXPECT_NEAR(b.sin2[1].at<float>(32, 32), 0.0, 1e-6);
}

TEST(OrangeMaps, WidthIsThePixelMaximumAndNormalised) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  builder.buildOrange({GraspRect{{32, 32}, 0.0, 30, 20}, GraspRect{{32, 32}, 5 * kDeg, 60, 20}}, m);
  EXPECT_NEAR(m.width[1].at<float>(32, 32), 60.0 / 150.0, 1e-6);
  builder.buildOrange({GraspRect{{32, 32}, 0.0, 400, 20}}, m);
  EXPECT_NEAR(m.width[1].at<float>(32, 32), 1.0, 1e-6);  // clipped at 150 px
}

TEST(OrangeMaps, SharedGraspKeepsTheSmallestJawByDefault) {
  const std::vector<GraspRect> lines{
      {{32, 32}, 0.0, 30, 20}, {{32, 32}, 0.0, 30, 6}, {{32, 32}, 0.0, 30, 12}};
  MapBuilder small(smallMaps());
  ASSERT_EQ(small.uniqueGrasps(lines).size(), 1u);
  EXPECT_DOUBLE_EQ(small.uniqueGrasps(lines)[0].jaw, 6);
  OrangeMaps m;
  small.buildOrange(lines, m);
  EXPECT_EQ(cv::countNonZero(m.graspability), 11 * 7);

  MapOptions o = smallMaps();
  o.jaw = JawChoice::kLargest;
  MapBuilder large(o);
  EXPECT_DOUBLE_EQ(large.uniqueGrasps(lines)[0].jaw, 20);
}

TEST(OrangeMaps, BackgroundTargets) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  builder.buildOrange({}, m);
  ASSERT_EQ(m.bins(), 3);
  EXPECT_FLOAT_EQ(m.cos2[0].at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m.sin2[2].at<float>(5, 5), 0.0f);
  EXPECT_EQ(cv::countNonZero(m.graspability), 0);
}

TEST(GgcnnMaps, LaterRectanglesOverwriteEarlierOnes) {
  MapBuilder builder(smallMaps());
  GgcnnMaps m;
  builder.buildGgcnn({GraspRect{{32, 32}, 0.0, 30, 20}, GraspRect{{32, 32}, 20 * kDeg, 60, 20}}, m);
  EXPECT_FLOAT_EQ(m.quality.at<float>(32, 32), 1.0f);
  EXPECT_NEAR(m.sin2.at<float>(32, 32), std::sin(40 * kDeg), 1e-6);
  EXPECT_NEAR(m.width.at<float>(32, 32), 60.0 / 150.0, 1e-6);
  builder.buildGgcnn({GraspRect{{32, 32}, 20 * kDeg, 60, 20}, GraspRect{{32, 32}, 0.0, 30, 20}}, m);
  EXPECT_NEAR(m.sin2.at<float>(32, 32), 0.0, 1e-6);
  EXPECT_NEAR(m.width.at<float>(32, 32), 30.0 / 150.0, 1e-6);
}

// GG-CNN's compat: its boxes are drawn around the corners' mean cast to int, so a box centred
// at column 32.9 covers what one at 32 does.
TEST(GgcnnMaps, TruncatedCornersDrawAroundTheIntegerCentre) {
  MapOptions o = smallMaps();
  o.compat_truncate_corners = true;
  MapBuilder builder(o);
  GgcnnMaps off, on;
  builder.buildGgcnn({GraspRect{{32.9, 32.9}, 0.0, 30, 20}}, off);
  builder.buildGgcnn({GraspRect{{32.0, 32.0}, 0.0, 30, 20}}, on);
  EXPECT_EQ(cv::countNonZero(off.quality != on.quality), 0);
  MapBuilder plain(smallMaps());
  plain.buildGgcnn({GraspRect{{32.9, 32.9}, 0.0, 30, 20}}, off);
  EXPECT_GT(cv::countNonZero(off.quality != on.quality), 0);
}

TEST(Maps, RectanglesOffTheMapAreClipped) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  builder.buildOrange({GraspRect{{0, 0}, 0.0, 30, 20}, GraspRect{{500, 500}, 0.0, 30, 20}}, m);
  EXPECT_EQ(cv::countNonZero(m.graspability), 6 * 11);  // the quarter inside the map
}

}  // namespace
}  // namespace orangesim::grasp
