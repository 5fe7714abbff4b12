// The project's own URDFs (robots/, objects/): valid for urdfdom's check_urdf, loadable into a
// world, and carrying the published masses and friction of shared/OBJECTS.md.
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/urdf_loader.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> projectUrdfs() {
  std::vector<std::string> out;
  for (const char* dir : {"robots", "objects"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(ORANGESIM_SOURCE_DIR) / dir)) {
      if (e.path().extension() == ".urdf") out.push_back(e.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Models, EveryUrdfPassesCheckUrdf) {
  const auto urdfs = projectUrdfs();
  ASSERT_GE(urdfs.size(), 11u);
  for (const auto& path : urdfs) {
    const std::string cmd = "check_urdf '" + path + "' > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << path;
  }
}

TEST(Models, EveryUrdfLoadsIntoAWorldAndSteps) {
  for (const auto& path : projectUrdfs()) {
    World world;
    const bool is_object =
        path.find("/objects/") != std::string::npos && path.find("table") == std::string::npos;
    Pose pose = Pose::Identity();
    pose.translate(Eigen::Vector3d(0, 0, is_object ? 0.5 : 0.0));
    Body& body = world.addBody(loadUrdf(path), pose, !is_object, fs::path(path).stem().string());
    EXPECT_NO_THROW(world.stepFor(0.05)) << path;
    EXPECT_GT(body.mass(), 0.0) << path;
  }
}

TEST(Models, YcbObjectsHaveThePublishedMassesAndFriction) {
  const std::pair<const char*, double> masses[] = {{"001_chips_can", 0.205},
                                                   {"003_cracker_box", 0.411},
                                                   {"016_pear", 0.049},
                                                   {"025_mug", 0.118},
                                                   {"061_foam_brick", 0.028}};
  for (const auto& [id, mass] : masses) {
    const UrdfFile u =
        loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/objects/" + id + "/" + id + ".urdf");
    ASSERT_TRUE(u.model->getRoot()->inertial) << id;
    EXPECT_NEAR(u.model->getRoot()->inertial->mass, mass, 1e-9) << id;
    const LinkContact& c = u.contacts.at(id);
    EXPECT_DOUBLE_EQ(c.lateral, std::string(id) == "016_pear" ? 0.6 : 0.5) << id;
    EXPECT_DOUBLE_EQ(c.rolling, 0.001);
    EXPECT_DOUBLE_EQ(c.spinning, 0.001);
  }
}

TEST(Models, RobotHasTheJointsOfRobotMd) {
  World world;
  Body& robot = world.addBody(
      loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/robots/tiago_dual/tiago_dual.urdf"),
      Pose::Identity(), true, "tiago");
  EXPECT_EQ(robot.joint("torso_lift_joint").type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(robot.joint("torso_lift_joint").upper, 0.35);
  for (const char* side : {"left", "right"}) {
    for (int k = 1; k <= 7; ++k) {
      EXPECT_EQ(robot.joint(std::string("arm_") + side + "_" + std::to_string(k) + "_joint").type,
                JointType::kRevolute);
    }
  }
  EXPECT_DOUBLE_EQ(robot.joint("gripper_left_finger_joint").effort, 16.0);
  EXPECT_DOUBLE_EQ(robot.joint("gripper_left_finger_joint").upper, 0.045);
  // Camera about 1.07 m high with the lift down (ROBOT.md), optical z along the head's x.
  const Pose camera = robot.linkPose("head_camera_optical_frame");
  EXPECT_NEAR(camera.translation().z(), 1.07, 0.03);
  EXPECT_NEAR(camera.rotation().col(2).x(), 1.0, 1e-6);
  robot.resetJoint("torso_lift_joint", 0.35);
  EXPECT_NEAR(robot.linkPose("head_camera_optical_frame").translation().z(), 1.42, 0.03);
}

}  // namespace
}  // namespace orangesim::sim
