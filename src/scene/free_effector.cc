#include "scene/free_effector.h"

#include <cmath>

#include "core/error.h"

namespace orangesim::scene {
namespace {

const char* kMountJoints[] = {"mount_x_joint",    "mount_y_joint",     "mount_z_joint",
                              "mount_roll_joint", "mount_pitch_joint", "mount_yaw_joint"};

}  // namespace

EffectorModel effectorModel(Effector e, const std::string& root, int jaw_cm) {
  if (e == Effector::kGripper) {
    if (jaw_cm != 0 && jaw_cm != 1 && jaw_cm != 2 && jaw_cm != 3 && jaw_cm != 4 && jaw_cm != 6)
      throw Error("gripper jaw of " + std::to_string(jaw_cm) + " cm (Jacquard's: 1, 2, 3, 4, 6)");
    const std::string file = jaw_cm == 0 ? "gripper_free.urdf"
                                         : "gripper_free_jaw_" + std::to_string(jaw_cm) + "cm.urdf";
    return {root + "/robots/gripper/" + file, "gripper_link", tcpLink(e), approachAxis(e)};
  }
  return {root + "/robots/hand/hand_free.urdf", "hand_link", tcpLink(e), approachAxis(e)};
}

const std::vector<std::string>& mountJointNames() {
  static const std::vector<std::string> joints(std::begin(kMountJoints), std::end(kMountJoints));
  return joints;
}

std::array<double, 6> mountJoints(const Pose& tcp, const Pose& mount_to_tcp) {
  const Pose mount = tcp * mount_to_tcp.inverse();
  const Eigen::Vector3d angles = mount.rotation().eulerAngles(0, 1, 2);
  const Eigen::Vector3d p = mount.translation();
  return {p.x(), p.y(), p.z(), angles.x(), angles.y(), angles.z()};
}

Mount::Mount(sim::World& world, sim::Body& body, const Pose& mount_to_tcp)
    : controller_(world, body, mountJointNames(), 10.0), mount_to_tcp_(mount_to_tcp) {}

void Mount::moveTo(const Pose& tcp) {
  const auto q = mountJoints(tcp, mount_to_tcp_);
  for (std::size_t i = 0; i < 6; ++i) controller_.setTarget(kMountJoints[i], q[i]);
}

void straightLine(sim::World& world, Mount& mount, const Pose& from, const Pose& to, double speed,
                  int settle_steps) {
  const double distance = (to.translation() - from.translation()).norm();
  const long steps = std::max(1L, std::lround(distance / speed / world.settings().time_step));
  for (long i = 1; i <= steps; ++i) {
    const double s = double(i) / double(steps);
    mount.moveTo(shifted(from, s * (to.translation() - from.translation())));
    world.step();
  }
  for (int i = 0; i < settle_steps; ++i) world.step();
}

}  // namespace orangesim::scene
