// Candidate grasps over a rendered image: centres where a grasp can be centred, openings that span
// the material with a margin the stroke cuts down, each placed in the world; the same draw for
// the same stream, and none without an object.
#include "dataset/candidates.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/units.h"

namespace orangesim::dataset {
namespace {

// Straight down from 1 m above the floor: a block 10 cm tall and about 4.6 cm wide.
struct TopView {
  render::Camera camera{render::CameraIntrinsics::fromFieldOfView(200, 200, 0.5, 0.1, 5.0),
                        render::lookAt({0, 0, 1}, {0, 0, 0})};
  cv::Mat depth = cv::Mat(200, 200, CV_32F, cv::Scalar(1.0f));
  cv::Mat mask = cv::Mat(200, 200, CV_8U, cv::Scalar(0));
  TopView() {
    depth(cv::Rect(90, 90, 20, 20)).setTo(0.9f);
    mask(cv::Rect(90, 90, 20, 20)).setTo(255);
  }
};

TEST(Candidates, OnTheObjectSpanningItAndWithinTheStroke) {
  const TopView v;
  CandidateOptions o;
  Rng rng = streamRng(4, 0);
  const std::vector<Candidate> c = sampleCandidates(v.depth, v.mask, v.camera, o, rng);
  ASSERT_FALSE(c.empty());
  const double fx = v.camera.intrinsics().fx;
  for (const Candidate& k : c) {
    EXPECT_GE(k.rect.center.col, 89);
    EXPECT_LE(k.rect.center.col, 110);
    EXPECT_GE(k.rect.center.row, 89);
    EXPECT_LE(k.rect.center.row, 110);
    EXPECT_FLOAT_EQ(float(k.depth), 0.9f);
    const double opening = k.rect.opening * k.depth / fx;  // m
    EXPECT_LE(opening, o.placement.max_opening + 1e-9);
    EXPECT_GE(opening, o.min_width + 2 * o.margin - 1e-9);  // material, and the margins
    EXPECT_LT(k.grasp.tcp.rotation().col(0).z(), -0.99);    // down the optical axis
  }
  Rng same = streamRng(4, 0);
  const std::vector<Candidate> again = sampleCandidates(v.depth, v.mask, v.camera, o, same);
  ASSERT_EQ(again.size(), c.size());
  EXPECT_EQ(again.front().rect.angle, c.front().rect.angle);
}

// The pre-check keeps the candidates whose contacts are about antipodal: across the square block
// that is the grasps square to its sides; it draws nothing, so it only removes candidates.
TEST(Candidates, ThePreCheckKeepsAntipodalContactsOnly) {
  const TopView v;
  CandidateOptions all;
  all.angles = 12;
  CandidateOptions checked = all;
  checked.antipodal_deg = 10;
  Rng a = streamRng(6, 0), b = streamRng(6, 0);
  const std::vector<Candidate> every = sampleCandidates(v.depth, v.mask, v.camera, all, a);
  const std::vector<Candidate> kept = sampleCandidates(v.depth, v.mask, v.camera, checked, b);
  ASSERT_FALSE(kept.empty());
  EXPECT_LT(kept.size(), every.size());
  std::size_t square = 0;
  for (const Candidate& c : every) square += c.contact_angle_deg <= 10;
  EXPECT_EQ(kept.size(), square);
  for (const Candidate& c : kept) {
    EXPECT_LE(c.contact_angle_deg, 10);
    // Square to a side: the opening axis along the columns or the rows.
    const double a = std::abs(std::remainder(c.rect.angle, kPi / 2));
    EXPECT_LT(a, degreesToRadians(12)) << c.rect.angle;
  }
}

// Beside the block, a slab 11.5 cm (50 px) square: wider than the 9 cm stroke whichever way it is
// closed across, except near its sides and corners, where a slanted line through a pixel can cut
// a chord of at most 7 cm (the stroke less 1 cm each side, 30.4 px). Centres are drawn where some
// closing line spans material the stroke can hold: on the block, and on the slab only within
// 12 px of its sides (at 12 px from two sides the corner's chord is 34 px); drawn anywhere on the
// mask, most land where no line fits and give nothing.
TEST(Candidates, CentresAreDrawnWhereTheStrokeCanSpanTheMaterial) {
  TopView v;
  const cv::Rect slab(20, 20, 50, 50), block(90, 90, 20, 20);
  v.depth(slab).setTo(0.9f);
  v.mask(slab).setTo(255);
  const CandidateOptions o;
  const std::vector<cv::Point> centres = graspableCentres(v.depth, v.mask, v.camera, o);
  int on_block = 0;
  for (const cv::Point& p : centres) {
    on_block += block.contains(p);
    if (block.contains(p)) continue;
    EXPECT_TRUE(slab.contains(p)) << p;
    EXPECT_FALSE(cv::Rect(32, 32, 26, 26).contains(p)) << p;
  }
  EXPECT_EQ(on_block, 100);  // every second row and column of the 20 x 20 block
  CandidateOptions anywhere = o;
  anywhere.centres = CentreSampling::kMask;
  Rng a = streamRng(4, 0), b = streamRng(4, 0);
  const std::vector<Candidate> graspable = sampleCandidates(v.depth, v.mask, v.camera, o, a);
  const std::vector<Candidate> mask = sampleCandidates(v.depth, v.mask, v.camera, anywhere, b);
  EXPECT_GT(graspable.size(), mask.size());
}

// A candidate across the middle of TopView's block, square to its sides: its chord is 4.6 cm.
bool squareAcrossTheMiddle(const Candidate& k) {
  return std::abs(k.rect.center.col - 99.5) < 3 && std::abs(k.rect.center.row - 99.5) < 3 &&
         std::abs(std::remainder(k.rect.angle, kPi / 2)) < 0.2;
}

// The margin: the opening is the material plus `margin` on each side as far as the stroke goes,
// and material the stroke cannot hold with `min_margin` on each side is no candidate.
TEST(Candidates, TheStrokeCutsTheMarginDownToTheLeastOne) {
  const TopView v;
  const double fx = v.camera.intrinsics().fx;
  CandidateOptions wide;
  wide.margin = 0.03;
  wide.min_margin = 0.01;
  Rng rng = streamRng(4, 0);
  const std::vector<Candidate> c = sampleCandidates(v.depth, v.mask, v.camera, wide, rng);
  ASSERT_FALSE(c.empty());
  // Every chord is at least min_width, 3 mm, and gets its 3 cm each side up to the stroke; one
  // square across the block's middle spans its 4.6 cm, and with 3 cm each side fills the stroke.
  int square = 0;
  for (const Candidate& k : c) {
    const double opening = k.rect.opening * k.depth / fx;
    EXPECT_GE(opening, wide.min_width + 2 * wide.margin - 1e-9);
    EXPECT_LE(opening, wide.placement.max_opening + 1e-9);
    if (!squareAcrossTheMiddle(k)) continue;
    ++square;
    EXPECT_NEAR(opening, wide.placement.max_opening, 1e-9);
  }
  EXPECT_GT(square, 0);
  // With 3 cm each side at least, the 4.6 cm across the middle no longer fits the stroke: only
  // chords across the block's corners, 3 cm at most, remain.
  CandidateOptions strict = wide;
  strict.min_margin = 0.03;
  Rng again = streamRng(4, 0);
  const std::vector<Candidate> corners = sampleCandidates(v.depth, v.mask, v.camera, strict, again);
  EXPECT_LT(corners.size(), c.size());
  for (const Candidate& k : corners) EXPECT_FALSE(squareAcrossTheMiddle(k));
}

// A second block 2.07 cm (9 px) beside the first along the rows: closing across the first towards
// it, the margin is the gap less a finger's 1 cm, not the 3 cm asked for.
TEST(Candidates, TheMarginLeavesAFingerRoomBesideTheMaterial) {
  TopView v;
  v.depth(cv::Rect(119, 90, 20, 20)).setTo(0.9f);
  v.mask(cv::Rect(119, 90, 20, 20)).setTo(255);
  const double fx = v.camera.intrinsics().fx, px_per_m = fx / 0.9;
  CandidateOptions o;
  o.margin = 0.03;
  o.min_margin = 0.005;
  o.angles = 12;
  Rng rng = streamRng(5, 0);
  int across = 0;
  for (const Candidate& c : sampleCandidates(v.depth, v.mask, v.camera, o, rng)) {
    if (c.rect.center.col > 110 || std::abs(c.rect.angle) > 0.15) continue;
    ++across;
    const double width = 20 / px_per_m, gap = 9 / px_per_m;
    EXPECT_NEAR(c.rect.opening / px_per_m, width + 2 * (gap - o.finger_thickness), 0.005);
  }
  EXPECT_GT(across, 0);
}

TEST(Candidates, NoObjectNoCandidates) {
  TopView v;
  v.mask.setTo(0);
  Rng rng = streamRng(4, 0);
  EXPECT_TRUE(sampleCandidates(v.depth, v.mask, v.camera, CandidateOptions{}, rng).empty());
}

}  // namespace
}  // namespace orangesim::dataset
