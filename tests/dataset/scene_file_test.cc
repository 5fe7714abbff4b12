// Scene files: poses and settings round-trip bit for bit (a replay must build the very world the
// annotation ran in), the file beside a grasps file is found by name, and bad files are errors
// naming them.
#include "dataset/scene_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::dataset {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

TEST(SceneFile, PosesAndSettingsRoundTripBitForBit) {
  Pose p = poseAt(0.1234567891234, -0.5, 0.25);
  p.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Pose back = poseFromJson(json::parse(poseJson(p).dump()));
  EXPECT_EQ(back.matrix(), p.matrix());
  GraspTrialSettings t;
  t.lift = 0.123;
  t.physics.time_step = 1.0 / 300;
  const GraspTrialSettings t2 = trialFromJson(json::parse(trialJson(t).dump()));
  EXPECT_EQ(t2.lift, t.lift);
  EXPECT_EQ(t2.physics.time_step, t.physics.time_step);
  EXPECT_THAT(testing::errorOf(
                  [] { poseFromJson(json::parse(R"({"translation": [1, 2], "rotation": []})")); }),
              HasSubstr("3 translation"));
}

TEST(SceneFile, AWrittenSceneReadsBack) {
  testing::TempDir dir;
  CandidateOptions c;
  c.placement.descent = 0.03;
  c.margin = 0.02;
  render::CameraIntrinsics k = render::CameraIntrinsics::fromFieldOfView(64, 64, 0.7, 0.1, 4);
  const json scene = {
      {"object", {{"name", "00001_box"}, {"family", "box"}, {"urdf", "b.urdf"}}},
      {"plane_friction", 0.9},
      {"object_pose", poseJson(poseAt(0, 0, 0.02))},
      {"camera", {{"pose", poseJson(poseAt(0, 0, 1))}, {"intrinsics", intrinsicsJson(k)}}},
      {"trial", trialJson(GraspTrialSettings{})},
      {"candidate", candidateJson(c)}};
  testing::writeFile(dir / "0_00001_box_scene.json", scene.dump());
  EXPECT_EQ(sceneFileOf(dir / "0_00001_box_grasps.txt"), dir / "0_00001_box_scene.json");
  const SceneFile f = readSceneFile(dir / "0_00001_box_scene.json");
  EXPECT_EQ(f.object, "00001_box");
  EXPECT_EQ(f.family, "box");
  EXPECT_EQ(f.scene.object_urdf, dir / "b.urdf");  // relative to the scene file
  EXPECT_DOUBLE_EQ(f.scene.plane_friction, 0.9);
  EXPECT_EQ(f.intrinsics.fx, k.fx);
  EXPECT_DOUBLE_EQ(f.candidates.placement.descent, 0.03);
  EXPECT_DOUBLE_EQ(f.candidates.margin, 0.02);
  EXPECT_DOUBLE_EQ(f.camera_pose.translation().z(), 1.0);
}

// A box's scene file on the plane, seen from 1 m above, with the candidate section `candidate`.
json boxScene(const json& candidate) {
  const render::CameraIntrinsics k = render::CameraIntrinsics::fromFieldOfView(64, 64, 0.7, 0.1, 4);
  return {{"object", {{"name", "00001_box"}, {"family", "box"}, {"urdf", "b.urdf"}}},
          {"plane_friction", 1.0},
          {"object_pose", poseJson(poseAt(0, 0, 0.02))},
          {"camera", {{"pose", poseJson(poseAt(0, 0, 1))}, {"intrinsics", intrinsicsJson(k)}}},
          {"trial", trialJson(GraspTrialSettings{})},
          {"candidate", candidate}};
}

// The protocol's approach is written when it is not Jacquard's optical axis, and a scene file
// without it (every one made before it existed) means the axis.
TEST(SceneFile, TheApproachIsKeptAndAnOlderFileMeansTheAxis) {
  CandidateOptions c;
  EXPECT_FALSE(candidateJson(c).contains("approach"));
  c.approach = trial::ApproachAxis::kLevel;
  json j = candidateJson(c);
  EXPECT_EQ(j.at("approach"), "level");
  json scene = boxScene(j);
  EXPECT_EQ(sceneFromJson(scene, "/d").candidates.approach, trial::ApproachAxis::kLevel);
  EXPECT_EQ(sceneFromJson(scene, "/d").candidates.aim().approach, trial::ApproachAxis::kLevel);
  scene["candidate"].erase("approach");
  EXPECT_EQ(sceneFromJson(scene, "/d").candidates.approach, trial::ApproachAxis::kOpticalAxis);
  scene["candidate"]["approach"] = "sideways";
  EXPECT_THAT(testing::errorOf([&] { sceneFromJson(scene, "/d"); }),
              HasSubstr("'sideways' is not an approach"));
}

// A scene on a table keeps the table; a scene file without one (every one made before tables
// existed) has the plane.
TEST(SceneFile, TheTableIsKeptAndAnOlderFileHasThePlane) {
  TableTop t;
  t.center = Eigen::Vector2d(-0.3, 0.1);
  t.size = Eigen::Vector2d(0.7, 1.1);
  t.yaw = 2.5;
  t.height = 0.6;
  json scene = boxScene(candidateJson(CandidateOptions{}));
  EXPECT_FALSE(sceneFromJson(scene, "/d").scene.table);
  scene["table"] = tableJson(t);
  const std::optional<TableTop> back = sceneFromJson(scene, "/d").scene.table;
  ASSERT_TRUE(back);
  EXPECT_EQ(back->center, t.center);
  EXPECT_EQ(back->size, t.size);
  EXPECT_EQ(back->yaw, t.yaw);
  EXPECT_EQ(back->height, t.height);
  scene["table"]["size"] = {0.7};
  EXPECT_THAT(testing::errorOf([&] { sceneFromJson(scene, "/d"); }), HasSubstr("table.size"));
  scene["table"]["size"] = {0.7, -1};
  EXPECT_THAT(testing::errorOf([&] { sceneFromJson(scene, "/d"); }), HasSubstr("positive"));
}

TEST(SceneFile, BadFilesAreErrorsNamingThem) {
  testing::TempDir dir;
  EXPECT_THAT(testing::errorOf([&] { readSceneFile(dir / "none_scene.json"); }),
              HasSubstr("none_scene.json"));
  testing::writeFile(dir / "bad_scene.json", "{\"object\": 3}");
  EXPECT_THAT(testing::errorOf([&] { readSceneFile(dir / "bad_scene.json"); }),
              HasSubstr("bad_scene.json: not a scene file"));
  EXPECT_THAT(testing::errorOf([] { sceneFileOf("image.png"); }),
              HasSubstr("not a Jacquard grasps file"));
}

}  // namespace
}  // namespace orangesim::dataset
