// The files a render of a scenario writes, and the scenario's camera section.
#include "experiment/render_scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "scenario/readers.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::experiment {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// A robot_view scenario renders through the robot's own head camera: ROBOT.md's intrinsics, the
// object among what it sees (scene/robot_view_test.cc checks where).
TEST(RenderScene, TheHeadCameraOfARobotViewSeesItsObject) {
  const SceneView v =
      renderScenario(kRoot + "/experiments/render/chips_can_view.yaml", kRoot, CameraChoice::kHead);
  EXPECT_EQ(v.frame.width, render::astraIntrinsics().width);
  EXPECT_DOUBLE_EQ(v.camera.intrinsics().fx, render::astraIntrinsics().fx);
  EXPECT_GT(v.camera.worldFromOptical().translation().z(), 1.0);  // the head, above the table
  bool object = false;
  for (std::uint32_t id : v.frame.ids) object = object || v.frame.id_names.at(id) == "object";
  EXPECT_TRUE(object);
}

TEST(RenderScene, WritesDepthInMetresAndTheCamera) {
  const SceneView v =
      renderScenario(kRoot + "/experiments/render/mug_view.yaml", kRoot, CameraChoice::kTop);
  testing::TempDir dir;
  writeSceneView(v, dir / "out");
  const cv::Mat depth = cv::imread(dir / "out/depth.tiff", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_32F);
  ASSERT_EQ(depth.cols, 640);
  // Straight down from 1 m above the table top: the table reads 1 m at the image's edge rows.
  EXPECT_NEAR(depth.at<float>(5, 320), 1.0, 1e-3);
  EXPECT_EQ(depth.at<float>(240, 320), v.frame.depthAt(320, 240));
  std::ifstream in(dir / "out/camera.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["intrinsics"]["fx"].get<double>(), 522, 1);
  EXPECT_NEAR(j["world_from_optical"][2][3].get<double>(), 1.72, 1e-9);
  EXPECT_EQ(j["segmentation"][0], "");
  EXPECT_THAT(testing::errorOf([&] { parseCameraChoice("side"); }),
              ::testing::HasSubstr("unknown camera 'side'"));
}

TEST(RenderScene, ScenarioCameraSetsIntrinsicsAndAFreePose) {
  testing::TempDir dir;
  testing::writeFile(dir / "v.yaml",
                     "object: 025_mug\neffector: robot_view\nobject_position: [0.7, 0.1]\n"
                     "camera: {width: 320, height: 240, fov_deg: 50, position: [0.2, 0.6, 1.3], "
                     "look_at: [0.7, 0.1, 0.76]}\n");
  const SceneView v = renderScenario(dir / "v.yaml", kRoot, CameraChoice::kFree);
  ASSERT_EQ(v.frame.width, 320);
  ASSERT_EQ(v.frame.height, 240);
  EXPECT_NEAR(v.camera.intrinsics().fx, 160 / std::tan(25 * M_PI / 180), 1e-9);
  EXPECT_EQ(v.frame.id_names.at(v.frame.idAt(160, 120)), "object");
  // Links on request: the robot's links each get their own id.
  const SceneView links =
      renderScenario(dir / "v.yaml", kRoot, CameraChoice::kFree, {}, render::Segmentation::kLink);
  EXPECT_EQ(links.frame.id_names.at(links.frame.idAt(160, 120)), "object/025_mug");
}

TEST(RenderScene, BadCameraSectionsAreErrorsNamingTheKey) {
  testing::TempDir dir;
  const std::string head = "object: 025_mug\neffector: robot_view\n";
  testing::writeFile(dir / "half.yaml", head + "camera: {position: [0, 0, 1]}\n");
  EXPECT_THAT(
      testing::errorOf([&] { renderScenario(dir / "half.yaml", kRoot, CameraChoice::kHead); }),
      ::testing::HasSubstr("needs both position and look_at"));
  testing::writeFile(dir / "fx.yaml", head + "camera: {fx: -5}\n");
  EXPECT_THAT(
      testing::errorOf([&] { renderScenario(dir / "fx.yaml", kRoot, CameraChoice::kHead); }),
      ::testing::HasSubstr("fx.yaml:3: key 'camera.fx'"));
  EXPECT_THAT(
      testing::errorOf([&] { renderScenario(dir / "fx.yaml", kRoot, CameraChoice::kHead); }),
      ::testing::HasSubstr("focal lengths must be positive"));
  testing::writeFile(dir / "none.yaml", head);
  EXPECT_THAT(
      testing::errorOf([&] { renderScenario(dir / "none.yaml", kRoot, CameraChoice::kFree); }),
      ::testing::HasSubstr("--camera free needs camera"));
}

}  // namespace
}  // namespace orangesim::experiment
