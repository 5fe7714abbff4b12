// scene: a free-floating end effector on its motor-driven 6-DoF mount (robots/gripper/
// gripper_free*.urdf, robots/hand/hand_free.urdf): its URDF and frames, the mount joint values
// that put its TCP at a pose, and a Mount that servoes the six joints along straight lines. The
// mount's motors have effort limits, so every force on an object goes through joints and
// contacts.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/pose.h"
#include "scene/effector.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::scene {

struct EffectorModel {
  std::string urdf, mount_link, tcp_link;
  Eigen::Vector3d approach_axis;  // in the TCP frame
};

// The end effector's model under project_root/robots/. A gripper's `jaw_cm` (1, 2, 3, 4 or 6)
// picks the pads of that width (Jacquard's jaw sizes); 0 is the robot's own 5 cm pads.
EffectorModel effectorModel(Effector e, const std::string& project_root, int jaw_cm = 0);

// The six joints of a free end effector's mount (x, y, z, roll, pitch, yaw), by name.
const std::vector<std::string>& mountJointNames();

// Mount joint values that put the TCP at `tcp` (world): x, y, z, then roll, pitch, yaw as
// chained joint rotations (R = Rx Ry Rz) of the mount link.
std::array<double, 6> mountJoints(const Pose& tcp, const Pose& mount_to_tcp);

// Drives the 6-DoF mount so that the end effector's TCP follows targets (world).
class Mount {
 public:
  Mount(sim::World& world, sim::Body& body, const Pose& mount_to_tcp);
  void moveTo(const Pose& tcp);

 private:
  sim::JointPositionController controller_;
  Pose mount_to_tcp_;
};

// Moves the TCP in a straight line from `from` to `to` at `speed` (m/s), stepping the world,
// then `settle_steps` more steps on the final target.
void straightLine(sim::World& world, Mount& mount, const Pose& from, const Pose& to, double speed,
                  int settle_steps = 24);

}  // namespace orangesim::scene
