// The analytic sample dataset: the same seed draws the same scene, and its annotations are dense
// and lie on the objects.
#include "grasp/synthetic_dataset.h"

#include <cmath>

#include <gtest/gtest.h>

#include "grasp/dataset.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

SynthOptions sampleOptions(int images) {
  SynthOptions o;
  o.images = images;
  o.seed = 42;
  o.image_size = 512;
  return o;
}

TEST(SyntheticDataset, SameSeedSameScene) {
  const SynthOptions o = sampleOptions(4);
  const SynthScene a = synthesizeScene(o, 3), b = synthesizeScene(o, 3);
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
  const SynthScene c = synthesizeScene(sampleOptions(4), 2);
  EXPECT_GT(cv::norm(a.depth, c.depth, cv::NORM_INF), 0.0);
}

TEST(SyntheticDataset, AnnotationsAreDenseAndLieOnObjects) {
  const SynthOptions o = sampleOptions(20);
  for (int i = 0; i < 20; ++i) {
    const SynthScene s = synthesizeScene(o, i);
    ASSERT_GT(s.grasps.size(), 20u) << "scene " << i;
    for (const GraspRect& g : s.grasps) {
      const int r = int(std::lround(g.center.row)), c = int(std::lround(g.center.col));
      ASSERT_GE(r, 0);
      ASSERT_LT(r, o.image_size);
      EXPECT_EQ(s.mask.at<uchar>(r, c), 255) << "grasp centre off the object in scene " << i;
      EXPECT_LE(g.opening, o.max_opening * o.image_size / o.scene_width + 1e-9);
    }
  }
}

TEST(SyntheticDataset, WrittenInJacquardsLayout) {
  testing::TempDir dir;
  SynthOptions o = sampleOptions(2);
  o.image_size = 64;
  o.views_per_object = 1;
  const SynthSummary s = writeSyntheticDataset(dir.path().string(), o, false);
  EXPECT_EQ(s.images, 2);
  const Dataset d = Dataset::open(dir.path().string());
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.imageSize(0), cv::Size(64, 64));
  EXPECT_FALSE(d.grasps(0).empty());
}

}  // namespace
}  // namespace orangesim::grasp
