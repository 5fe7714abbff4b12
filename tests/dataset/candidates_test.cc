// Candidate grasps over a rendered image: centres on the object's mask, openings that span the
// material and fit the stroke, each placed in the world; the same draw for the same stream, and
// none without an object.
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

TEST(Candidates, NoObjectNoCandidates) {
  TopView v;
  v.mask.setTo(0);
  Rng rng = streamRng(4, 0);
  EXPECT_TRUE(sampleCandidates(v.depth, v.mask, v.camera, CandidateOptions{}, rng).empty());
}

}  // namespace
}  // namespace orangesim::dataset
