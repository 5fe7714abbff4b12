// The views of one drop (DatasetOptions::scene_views): a further view looks along the first's
// optical axis, a rectangle carried into it reads back to the same grasp, a grasp hidden there
// does not, and a dataset made with them holds every view's annotations as grasps that succeed
// when the simulated grasp test replays them from that view.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/units.h"
#include "dataset/dataset_generation.h"
#include "dataset/detail_scene_views.h"
#include "dataset/scene_file.h"
#include "grasp/dataset.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::dataset {
namespace {

using internal::furtherView;
using internal::readsBackTo;
using internal::rectInView;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// One drop of one object seen `views` times, `centers` x `angles` candidates, one jaw.
DatasetOptions oneDrop(const std::string& out, int views, ObjectFamily family, int size,
                       int centers, int angles) {
  DatasetOptions o;
  o.out = out;
  o.images = o.views = o.scene_views = views;
  o.families = {family};
  o.image_size = size;
  o.candidates.centers = centers;
  o.candidates.angles = angles;
  o.jaws = {2};
  o.progress = false;
  return o;
}

render::Camera topDown(double height) {
  const auto k = render::CameraIntrinsics::fromFieldOfView(200, 200, degreesToRadians(40), 0.1, 4);
  return render::Camera(k, render::lookAt(Eigen::Vector3d(0, 0, height), Eigen::Vector3d::Zero()));
}

// What `camera` sees of a plane at z = 0 with a 6 x 4 cm block 3 cm tall at the origin.
cv::Mat blockDepth(const render::Camera& camera) {
  const render::CameraIntrinsics& k = camera.intrinsics();
  cv::Mat depth(k.height, k.width, CV_32F);
  const Pose optical_from_world = camera.worldFromOptical().inverse();
  const Eigen::Vector3d eye = camera.worldFromOptical().translation();
  for (int r = 0; r < k.height; ++r)
    for (int c = 0; c < k.width; ++c) {
      const Eigen::Vector3d ray = (camera.deproject(c + 0.5, r + 0.5, 1.0) - eye).normalized();
      Eigen::Vector3d hit = eye + ray * ((0.03 - eye.z()) / ray.z());
      if (std::abs(hit.x()) > 0.03 || std::abs(hit.y()) > 0.02)
        hit = eye + ray * (-eye.z() / ray.z());
      depth.at<float>(r, c) = float((optical_from_world * hit).z());
    }
  return depth;
}

TEST(SceneViews, AFurtherViewLooksAlongTheFirstAxisAndKeepsTheObjectInSight) {
  const render::Camera first = topDown(0.7);
  Rng rng = streamRng(3, 0);
  for (int i = 0; i < 20; ++i) {
    const render::Camera v = furtherView(first, Eigen::Vector3d::Zero(), 0.05, 0.5, 1.0, rng);
    EXPECT_GT(
        v.worldFromOptical().rotation().col(2).dot(first.worldFromOptical().rotation().col(2)),
        1 - 1e-12);
    const Eigen::Vector3d seen = v.project(Eigen::Vector3d::Zero());
    EXPECT_NEAR(seen.x(), 100, 50);  // in the middle half of the 200 x 200 image
    EXPECT_NEAR(seen.y(), 100, 50);
    EXPECT_GE(seen.z(), 0.5 - 1e-9);
    EXPECT_LE(seen.z(), 1.0 + 1e-9);
    for (double side : {-0.05, 0.05}) {  // the object's extent stays inside the image
      const Eigen::Vector3d edge = v.project(Eigen::Vector3d(side, side, 0));
      EXPECT_GT(edge.x(), 0);
      EXPECT_LT(edge.x(), 200);
      EXPECT_GT(edge.y(), 0);
      EXPECT_LT(edge.y(), 200);
    }
  }
}

TEST(SceneViews, ARectangleCarriedIntoAnotherViewReadsBackToTheSameGrasp) {
  const render::Camera a = topDown(0.7);
  Rng rng = streamRng(5, 0);
  const render::Camera b = furtherView(a, Eigen::Vector3d::Zero(), 0.05, 0.5, 1.0, rng);
  const cv::Mat depth_a = blockDepth(a), depth_b = blockDepth(b);
  // Across the block's 4 cm side, seen from a.
  grasp::GraspRect rect;
  const Eigen::Vector3d centre = a.project(Eigen::Vector3d(0, 0, 0.03));
  rect.center = {centre.y() - 0.5, centre.x() - 0.5};
  const Eigen::Vector3d end = a.project(Eigen::Vector3d(0, 0.03, 0.03));
  const Eigen::Vector2d span = (end - centre).head<2>();
  rect.angle = grasp::wrapAngle(std::atan2(-span.y(), span.x()));
  rect.opening = 2 * span.norm();
  rect.jaw = 10;
  trial::PlacementOptions placement;
  trial::PlacedGrasp executed;
  ASSERT_TRUE(trial::graspFromRect(rect, depth_a, a, placement, executed));
  const double d = trial::centreDepth(depth_a, rect.center.row, rect.center.col);
  const internal::ViewRect seen = rectInView(rect, d, a, b);
  EXPECT_NEAR(seen.depth, (b.worldFromOptical().inverse() * Eigen::Vector3d(0, 0, 0.03)).z(), 1e-3);
  EXPECT_TRUE(readsBackTo(seen.rect, depth_b, b, placement, {}, executed));
  // Into the same view it is the same rectangle.
  const internal::ViewRect same = rectInView(rect, d, a, a);
  EXPECT_NEAR(same.rect.center.row, rect.center.row, 1e-6);
  EXPECT_NEAR(same.rect.opening, rect.opening, 1e-6);
  EXPECT_NEAR(grasp::angleDifference(same.rect.angle, rect.angle), 0, 1e-9);
  // Turned by 10 degrees or shifted by 1 cm it is another grasp.
  grasp::GraspRect turned = seen.rect;
  turned.angle = grasp::wrapAngle(turned.angle + degreesToRadians(10));
  EXPECT_FALSE(readsBackTo(turned, depth_b, b, placement, {}, executed));
  grasp::GraspRect shifted = seen.rect;
  shifted.center.col += 0.01 * b.intrinsics().fx / seen.depth;
  EXPECT_FALSE(readsBackTo(shifted, depth_b, b, placement, {}, executed));
}

// Jacquard's optical-axis protocol and the level closing alike.
class EveryView : public ::testing::TestWithParam<trial::ApproachAxis> {};

TEST_P(EveryView, OfADropHoldsGraspsThatReplayFromIt) {
  testing::TempDir dir;
  DatasetOptions o = oneDrop(dir / "d", 3, ObjectFamily::kCylinder, 160, 6, 3);
  o.candidates.approach = GetParam();
  if (GetParam() == trial::ApproachAxis::kLevel) {  // as the robot's head sees the table
    o.min_tilt_deg = 35;
    o.max_tilt_deg = 45;
    o.candidates.centers = 12;
  }
  const DatasetSummary s = generateDataset(o, kRoot);
  EXPECT_EQ(s.images, 3);
  ASSERT_GT(s.successes, 0);
  // Successes carried into the other two views (executed again there, and kept where they
  // held): nearly all of them straight down, fewer in the tilted views of the level closing.
  EXPECT_GT(s.annotated, (GetParam() == trial::ApproachAxis::kLevel ? 1 : 2) * s.successes);
  const grasp::Dataset d = grasp::Dataset::open(dir / "d");
  ASSERT_EQ(d.size(), 3u);
  std::vector<SceneFile> scenes;
  for (const grasp::Sample& sample : d.samples())
    scenes.push_back(readSceneFile(sceneFileOf(sample.grasps)));
  for (std::size_t i = 1; i < scenes.size(); ++i) {
    EXPECT_TRUE(scenes[i].scene.object_pose.isApprox(scenes[0].scene.object_pose, 0));
    EXPECT_FALSE(scenes[i].camera_pose.isApprox(scenes[0].camera_pose, 1e-3));
    EXPECT_FALSE(d.grasps(i).empty());
  }
  // Every line of the further views, executed again from its own view's rectangle and scene
  // file, as the simulated grasp test does: each was executed there and held.
  int replayed = 0, held = 0;
  for (std::size_t i = 1; i < scenes.size(); ++i) {
    const SceneFile& sf = scenes[i];
    const render::Camera camera(sf.intrinsics, sf.camera_pose);
    const GraspTrials trials(sf.scene, kRoot, sf.trial, {2});
    for (const grasp::GraspRect& rect : d.grasps(i)) {
      trial::PlacedGrasp g;
      ASSERT_EQ(sf.candidates.approach, GetParam());
      ASSERT_TRUE(trial::graspFromRect(rect, d.depth(i), camera, sf.candidates.placement, g,
                                       sf.candidates.aim()));
      ++replayed;
      held += trials.run(g, 2).success;
    }
  }
  EXPECT_EQ(held, replayed);
}

INSTANTIATE_TEST_SUITE_P(Approaches, EveryView,
                         ::testing::Values(trial::ApproachAxis::kOpticalAxis,
                                           trial::ApproachAxis::kLevel),
                         [](const auto& info) { return trial::toString(info.param); });

TEST(SceneViews, AStoppedDropIsMadeAgainWhole) {
  testing::TempDir dir;
  DatasetOptions o = oneDrop(dir / "d", 2, ObjectFamily::kBox, 128, 3, 2);
  generateDataset(o, kRoot);
  const grasp::Dataset d = grasp::Dataset::open(dir / "d");
  const std::string second = d.samples()[1].grasps;
  const std::string before = testing::readFile(second);
  std::filesystem::remove(second);
  o.resume = true;
  const DatasetSummary s = generateDataset(o, kRoot);
  EXPECT_EQ(s.resumed, 0);  // the drop's first image is made again with its second
  EXPECT_EQ(s.images, 2);
  EXPECT_EQ(testing::readFile(second), before);
  o.scene_views = 3;
  EXPECT_THAT(testing::errorOf([&] { generateDataset(o, kRoot); }),
              ::testing::HasSubstr("--scene-views"));
}

}  // namespace
}  // namespace orangesim::dataset
