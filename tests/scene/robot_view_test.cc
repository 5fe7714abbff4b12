// The robot looking at an object on the table through its head camera.
#include "scene/robot_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "render/depth_camera.h"
#include "testutil/error_of.h"

namespace orangesim::scene {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

const RobotModel& robot() {
  static const RobotModel model(kRoot);
  return model;
}

struct View {
  render::Frame frame;
  render::Camera camera;
};

TEST(RobotView, HeadCameraSeesTheObjectOnTheTable) {
  RobotViewScenario s;  // the chips can 0.7 m ahead
  const auto world = buildRobotView(s, robot(), kRoot);
  render::DepthCamera head(render::astraIntrinsics());
  const Pose optical = world->body(robot::kBody).linkPose(robot::kCameraLink);
  const View v{head.capture(*world, optical), render::Camera(head.intrinsics(), optical)};
  ASSERT_EQ(v.frame.width, 640);
  // The can's centre (on the table, half its 250 mm height up) projects onto the can's id.
  const Eigen::Vector3d centre = v.camera.project({0.7, 0.0, 0.72 + 0.125});
  ASSERT_GT(centre.z(), 0.3);
  const int u = int(centre.x()), row = int(centre.y());
  ASSERT_TRUE(u >= 0 && u < 640 && row >= 0 && row < 480);
  EXPECT_EQ(v.frame.id_names.at(v.frame.idAt(u, row)), "object");
  // Its depth there is the distance to the can's front, between the camera and the centre.
  EXPECT_LT(v.frame.depthAt(u, row), centre.z());
  EXPECT_GT(v.frame.depthAt(u, row), centre.z() - 0.08);
  // The table fills the bottom rows; the robot's own arms are out of view.
  EXPECT_EQ(v.frame.id_names.at(v.frame.idAt(320, 470)), "table");
  for (std::uint32_t id : v.frame.ids) ASSERT_NE(v.frame.id_names.at(id), "robot");
}

TEST(RobotView, BadJointsAreErrorsNamingThem) {
  RobotViewScenario s;
  s.joints["no_such_joint"] = 0;
  EXPECT_THAT(testing::errorOf([&] { buildRobotView(s, robot(), kRoot); }),
              ::testing::HasSubstr("no_such_joint"));
  s.joints.erase("no_such_joint");
  s.joints["head_2_joint"] = 3.0;
  EXPECT_THAT(testing::errorOf([&] { buildRobotView(s, robot(), kRoot); }),
              ::testing::HasSubstr("head_2_joint = 3.000 is outside its limits"));
}

}  // namespace
}  // namespace orangesim::scene
