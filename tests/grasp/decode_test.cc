#include "grasp/decode.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

constexpr double kDeg = kPi / 180.0;

MapOptions smallMaps() {
  MapOptions o;
  o.size = 96;
  return o;
}

TEST(DecodeOrange, PerfectMapsGiveBackEachBinsGrasp) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  const GraspRect a{{30, 30}, -60 * kDeg, 45, 12};
  const GraspRect b{{60, 64}, 10 * kDeg, 60, 20};
  const GraspRect c{{70, 20}, 50 * kDeg, 30, 10};
  builder.buildOrange({a, b, c}, m);
  const OrangeDecoding d = decodeOrange(m);
  ASSERT_EQ(d.per_bin.size(), 3u);
  const GraspRect* truth[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const DecodedGrasp& g = d.per_bin[static_cast<std::size_t>(k)];
    EXPECT_EQ(g.bin, k);
    EXPECT_NEAR(g.score, 1.0, 1e-6);
    EXPECT_NEAR(g.rect.center.row, truth[k]->center.row, 1.0);
    EXPECT_NEAR(g.rect.center.col, truth[k]->center.col, 1.0);
    EXPECT_NEAR(angleDifference(g.rect.angle, truth[k]->angle), 0, 1e-5);
    EXPECT_NEAR(g.rect.opening, truth[k]->opening, 1e-4);
    EXPECT_NEAR(g.rect.jaw, truth[k]->opening / 2, 1e-4);
  }
  EXPECT_EQ(d.best.bin, 0);  // ties keep the first bin
}

TEST(DecodeOrange, OccupancyAndGraspabilityGateTheQuality) {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  builder.buildOrange({GraspRect{{30, 30}, 0.0, 45, 12}, GraspRect{{60, 60}, 60 * kDeg, 45, 12}},
                      m);
  m.occupancy[1] *= 0.5;  // a network unsure about bin 1
  const OrangeDecoding d = decodeOrange(m);
  EXPECT_EQ(d.best.bin, 2);
  EXPECT_NEAR(d.per_bin[1].score, 0.5, 1e-6);
}

// A network's ragged map: a lone spike off the grasp beats the grasp's region pixel by pixel.
// The raw argmax (the paper) takes the spike; the filter takes the region's centre, and reads the
// angle and the opening there.
// kRegion's maps with its bin's quality at 0.8 and a lone spike of 0.95 at (10, 80), far from it.
const GraspRect kRegion{{50, 40}, 0.0, 45, 12};
OrangeMaps regionAndSpike() {
  MapBuilder builder(smallMaps());
  OrangeMaps m;
  builder.buildOrange({kRegion}, m);
  m.quality[1] *= 0.8;
  m.quality[1].at<float>(10, 80) = 0.95;
  m.graspability.at<float>(10, 80) = 1;
  m.occupancy[1].at<float>(10, 80) = 1;
  m.width[1].at<float>(10, 80) = 0.01;
  return m;
}

TEST(DecodeOrange, TheFilterPrefersARegionToALonePixel) {
  const OrangeMaps m = regionAndSpike();
  const GraspRect& grasp = kRegion;
  const OrangeDecoding raw = decodeOrange(m, {150.0, 0, {}});
  EXPECT_EQ(raw.best.rect.center.row, 10);
  EXPECT_EQ(raw.best.rect.center.col, 80);
  const OrangeDecoding filtered = decodeOrange(m, {150.0, 2.0, {}});
  EXPECT_EQ(filtered.best.bin, 1);
  EXPECT_NEAR(filtered.best.rect.center.row, grasp.center.row, 1.0);
  EXPECT_NEAR(filtered.best.rect.center.col, grasp.center.col, 1.0);
  EXPECT_NEAR(angleDifference(filtered.best.rect.angle, grasp.angle), 0, 1e-5);
  // The shrunken box is 15 px along the opening and 12 across: the blur of W by 1 px at its
  // centre is the annotated opening.
  EXPECT_NEAR(filtered.best.rect.opening, grasp.opening, 0.5);
  EXPECT_LT(filtered.best.score, 0.8);  // the blurred final quality
}

// More grasps a bin for an arm that cannot reach the best: the next peak of the same bin, far from
// the best; none from a bin that is zero everywhere, and none at all by default (the paper).
TEST(DecodeOrange, KeepsEachBinsNextPeaks) {
  const OrangeMaps m = regionAndSpike();
  const GraspRect& grasp = kRegion;
  EXPECT_TRUE(decodeOrange(m).runners_up.empty());
  OrangeDecodeOptions o;
  o.peaks.per_bin = 2;
  o.peaks.distance = 10;
  const OrangeDecoding d = decodeOrange(m, o);
  EXPECT_EQ(d.per_bin[1].rect.center.row, 10);
  ASSERT_EQ(d.runners_up.size(), 1u);
  const DecodedGrasp& next = d.runners_up[0];
  EXPECT_EQ(next.bin, 1);
  EXPECT_NEAR(next.score, 0.8, 1e-6);
  EXPECT_NEAR(next.rect.center.row, grasp.center.row, 12.0);
  EXPECT_NEAR(next.rect.center.col, grasp.center.col, 12.0);
  EXPECT_NEAR(angleDifference(next.rect.angle, grasp.angle), 0, 1e-5);
  o.peaks.per_bin = 5;
  for (const DecodedGrasp& g : decodeOrange(m, o).runners_up) {
    EXPECT_EQ(g.bin, 1);
    EXPECT_GT(std::max(std::abs(g.rect.center.row - 10), std::abs(g.rect.center.col - 80)), 10);
  }
  // A border of 12 px leaves the spike out: the bin's best is the grasp's region.
  o.peaks.border = 12;
  const OrangeDecoding inner = decodeOrange(m, o);
  EXPECT_NEAR(inner.per_bin[1].score, 0.8, 1e-6);
  EXPECT_NEAR(inner.per_bin[1].rect.center.row, grasp.center.row, 12.0);
  for (const DecodedGrasp& g : inner.runners_up) EXPECT_GE(g.rect.center.row, 12);
}

TEST(GaussianAt, MatchesTheFullBlur) {
  cv::Mat img(40, 50, CV_32F);
  cv::randu(img, 0.0, 1.0);
  const cv::Mat blurred = gaussianBlur(img, 2.0);
  for (auto [r, c] : {std::pair{0, 0}, std::pair{5, 7}, std::pair{39, 49}, std::pair{20, 48}}) {
    EXPECT_NEAR(gaussianAt(img, r, c, 2.0), blurred.at<float>(r, c), 1e-5);
  }
}

TEST(GaussianBlur, SparseMapsBlurOnlyWhereNeededWithTheSameValues) {
  cv::Mat img = cv::Mat::zeros(60, 80, CV_32F);
  img(cv::Rect(2, 30, 6, 5)) = 1.0f;  // near the left border: replication matters
  const cv::Mat blurred = gaussianBlur(img, 2.0);
  for (auto [r, c] : {std::pair{32, 4}, std::pair{32, 0}, std::pair{25, 12}, std::pair{5, 70},
                      std::pair{32, 17}}) {
    EXPECT_NEAR(blurred.at<float>(r, c), gaussianAt(img, r, c, 2.0), 1e-6) << r << "," << c;
  }
  EXPECT_EQ(blurred.at<float>(5, 70), 0.0f);
}

TEST(FindPeaks, RespectsThresholdDistanceAndBorder) {
  cv::Mat img = cv::Mat::zeros(100, 100, CV_32F);
  img.at<float>(50, 50) = 1.0f;
  img.at<float>(55, 55) = 0.9f;  // too close to the first
  img.at<float>(70, 25) = 0.8f;
  img.at<float>(5, 5) = 0.95f;   // in the border
  img.at<float>(30, 70) = 0.1f;  // below threshold
  const auto peaks = findPeaks(img, 20, 0.2, 5, 20);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_EQ(peaks[0], cv::Point(50, 50));
  EXPECT_EQ(peaks[1], cv::Point(25, 70));
  const auto all = findPeaks(img, 20, 0.2, 5, 0);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(findPeaks(img, 20, 0.2, 1, 0)[0], cv::Point(50, 50));
  EXPECT_TRUE(findPeaks(img, 20, 2.0, 1, 0).empty());
}

// GG-CNN's reference pipeline, to the bit: overlapping boxes of quality blurred as skimage does
// (values recorded with skimage 0.19 / scipy on Debian 12), and the maximum peak_local_max
// returns among the 8 equal ones, (row 62, col 52), where row order gives (61, 49).
TEST(FindPeaks, NumpyTiesPickThePixelGgcnnsCodePicks) {
  cv::Mat image = cv::Mat::zeros(96, 96, CV_32F);
  for (const cv::Rect& box :
       {cv::Rect(41, 53, 20, 18), cv::Rect(45, 56, 20, 12), cv::Rect(52, 48, 13, 19),
        cv::Rect(34, 25, 27, 14), cv::Rect(40, 56, 29, 8)})
    image(box) = 1.0f;
  const cv::Mat q = gaussianBlurAsScipy(image, 2.0);
  EXPECT_EQ(q.at<float>(53, 41), 0.3778586983680725f);
  EXPECT_EQ(q.at<float>(25, 34), 0.35968488454818726f);
  EXPECT_EQ(q.at<float>(40, 50), 0.2242419272661209f);
  double top;
  cv::minMaxLoc(q, nullptr, &top);
  EXPECT_EQ(cv::countNonZero(q == float(top)), 8);  // exactly equal, as in the reference
  const auto numpy = findPeaks(q, 20, 0.2, 1, 20, PeakTies::kNumpyArgsort);
  ASSERT_EQ(numpy.size(), 1u);
  EXPECT_EQ(numpy[0], cv::Point(52, 62));  // (x = col, y = row)
  const auto rows = findPeaks(q, 20, 0.2, 1, 20);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0], cv::Point(49, 61));
}

TEST(DecodeGgcnn, RecoversAnIsolatedGrasp) {
  MapBuilder builder(smallMaps());
  GgcnnMaps m;
  const GraspRect g{{48, 40}, 25 * kDeg, 60, 24};
  builder.buildGgcnn({g}, m);
  const auto d = decodeGgcnn(m, GgcnnDecodeOptions{});
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->rect.center.row, 48, 1.5);
  EXPECT_NEAR(d->rect.center.col, 40, 1.5);
  EXPECT_NEAR(angleDifference(d->rect.angle, g.angle), 0, 1e-4);
  EXPECT_NEAR(d->rect.opening, 60, 1.0);
}

TEST(DecodeGgcnn, BorderQuirkDropsAGraspNearTheCorner) {
  MapBuilder builder(smallMaps());
  GgcnnMaps m;
  builder.buildGgcnn({GraspRect{{6, 6}, 0.0, 15, 8}}, m);
  GgcnnDecodeOptions o;
  EXPECT_TRUE(decodeGgcnn(m, o).has_value());
  o.compat_exclude_border = true;
  const auto d = decodeGgcnn(m, o);
  EXPECT_FALSE(d.has_value() && d->rect.center.row < 20);
}

TEST(DecodeGgcnn, RawAngleBlurQuirkBreaksNearNinetyDegrees) {
  MapBuilder builder(smallMaps());
  GgcnnMaps m;
  // Two overlapping grasps at +88 and -88 degrees: the same orientation within 4 degrees.
  builder.buildGgcnn(
      {GraspRect{{48, 44}, 88 * kDeg, 60, 30}, GraspRect{{48, 52}, -88 * kDeg, 60, 30}}, m);
  GgcnnDecodeOptions o;
  const auto good = decodeGgcnn(m, o);
  o.compat_blur_raw_angle = true;
  const auto quirk = decodeGgcnn(m, o);
  ASSERT_TRUE(good && quirk);
  EXPECT_LT(angleDifference(good->rect.angle, kPi / 2), 3 * kDeg);
  EXPECT_GT(angleDifference(quirk->rect.angle, kPi / 2), 30 * kDeg);
}

}  // namespace
}  // namespace orangesim::grasp
