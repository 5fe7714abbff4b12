#include "experiment/hold.h"

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/log.h"
#include "sim/gripper_controller.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::experiment {
namespace {

const char* kMountJoints[] = {"mount_x_joint",    "mount_y_joint",     "mount_z_joint",
                              "mount_roll_joint", "mount_pitch_joint", "mount_yaw_joint"};

struct EffectorModel {
  std::string urdf, mount_link, tcp_link;
  Eigen::Vector3d approach_axis;  // in the TCP frame
};

EffectorModel model(Effector e, const std::string& root) {
  if (e == Effector::kGripper) {
    return {root + "/robots/gripper/gripper_free.urdf", "gripper_link", "gripper_grasping_frame",
            Eigen::Vector3d::UnitX()};
  }
  return {root + "/robots/hand/hand_free.urdf", "hand_link", "hand_grasping_frame",
          Eigen::Vector3d::UnitY()};
}

// Mount joint values that put the TCP at `tcp` (world): x, y, z, then roll, pitch, yaw as chained
// joint rotations (R = Rx Ry Rz) of the mount link.
std::array<double, 6> mountJoints(const Pose& tcp, const Pose& mount_to_tcp) {
  const Pose mount = tcp * mount_to_tcp.inverse();
  const Eigen::Vector3d angles = mount.rotation().eulerAngles(0, 1, 2);
  const Eigen::Vector3d p = mount.translation();
  return {p.x(), p.y(), p.z(), angles.x(), angles.y(), angles.z()};
}

// Drives the 6-DoF mount so that the end effector's TCP follows targets (world).
class Mount {
 public:
  Mount(sim::World& world, sim::Body& body, const Pose& mount_to_tcp)
      : controller_(world, body, mountJointNames(), 10.0), mount_to_tcp_(mount_to_tcp) {}

  void moveTo(const Pose& tcp) {
    const auto q = mountJoints(tcp, mount_to_tcp_);
    for (int i = 0; i < 6; ++i)
      controller_.setTarget(kMountJoints[i], q[static_cast<std::size_t>(i)]);
  }

 private:
  sim::JointPositionController controller_;
  Pose mount_to_tcp_;
};

// One line per phase for --trace: where the object is and what touches it.
void tracePhase(bool on, const std::string& phase, const sim::World& world, const sim::Body& object,
                const Pose& start) {
  if (!on) return;
  std::string touching;
  for (const auto& c : world.contacts("object")) {
    const std::string other = c.body_b + "/" + c.link_b;
    if (touching.find(other) == std::string::npos)
      touching += (touching.empty() ? "" : ", ") + other;
  }
  const Eigen::Vector3d d = object.linkPose(-1).translation() - start.translation();
  log().info("t = {:6.3f} s  after {:<8} object moved ({:+.3f}, {:+.3f}, {:+.3f}) m; touching: {}",
             world.time(), phase, d.x(), d.y(), d.z(), touching.empty() ? "nothing" : touching);
}

Pose shifted(const Pose& p, const Eigen::Vector3d& world_offset) {
  Pose q = p;
  q.translation() += world_offset;
  return q;
}

// Moves the TCP in a straight line from `from` to `to` at `speed`, stepping the world.
void straightLine(sim::World& world, Mount& mount, const Pose& from, const Pose& to, double speed) {
  const double distance = (to.translation() - from.translation()).norm();
  const long steps = std::max(1L, std::lround(distance / speed / world.settings().time_step));
  for (long i = 1; i <= steps; ++i) {
    const double s = double(i) / double(steps);
    mount.moveTo(shifted(from, s * (to.translation() - from.translation())));
    world.step();
  }
  // Let the mount settle on the final target.
  for (int i = 0; i < 24; ++i) world.step();
}

Pose pregraspPose(const HoldScenario& sc, const EffectorModel& em) {
  return shifted(sc.grasp, -sc.pregrasp * (sc.grasp.rotation() * em.approach_axis));
}

}  // namespace

std::string toString(Effector e) { return e == Effector::kGripper ? "gripper" : "hand"; }

Effector parseEffector(const std::string& name) {
  if (name == "gripper") return Effector::kGripper;
  if (name == "hand") return Effector::kHand;
  throw Error("unknown end effector '" + name + "' (use gripper or hand)");
}

const std::vector<std::string>& mountJointNames() {
  static const std::vector<std::string> joints(std::begin(kMountJoints), std::end(kMountJoints));
  return joints;
}

std::string objectUrdfPath(const std::string& project_root, const std::string& id) {
  return project_root + "/objects/" + id + "/" + id + ".urdf";
}

std::vector<Pose> perturbedGrasps(const Pose& grasp, double d) {
  std::vector<Pose> out{grasp};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d offset = Eigen::Vector3d::Zero();
      offset[axis] = sign * d;
      out.push_back(shifted(grasp, offset));
    }
  }
  return out;
}

sim::SceneDescription holdScene(const HoldScenario& sc, const std::string& project_root) {
  const EffectorModel em = model(sc.effector, project_root);
  sim::SceneDescription d;
  d.physics = sc.physics;
  sim::SceneBox table{"table", sc.table_size, Pose::Identity(), sc.table_friction};
  table.pose.translate(Eigen::Vector3d(sc.table_center.x(), sc.table_center.y(),
                                       sc.table_height - sc.table_size.z() / 2));
  d.boxes.push_back(table);
  d.bodies.push_back({"object", sc.object_urdf, sc.object_pose, false, sc.object_friction, {}, {}});
  sim::SceneBody effector{"effector", em.urdf, Pose::Identity(), true, -1, {}, {}};
  const auto q = mountJoints(pregraspPose(sc, em), sim::fixedTransform(sim::loadUrdf(em.urdf),
                                                                       em.mount_link, em.tcp_link));
  for (int i = 0; i < 6; ++i) effector.joints[kMountJoints[i]] = q[static_cast<std::size_t>(i)];
  if (sc.effector == Effector::kGripper) {
    effector.joints["gripper_left_finger_joint"] = sc.gripper_opening;
    effector.joints["gripper_right_finger_joint"] = sc.gripper_opening;
  }
  d.bodies.push_back(effector);
  for (sim::SceneBody& b : d.bodies) {
    const auto it = sc.contacts.find(b.name);
    if (it != sc.contacts.end()) b.contacts = it->second;
  }
  return d;
}

HoldRecord runHold(const HoldScenario& sc, const std::string& project_root) {
  const auto wall_start = std::chrono::steady_clock::now();
  const EffectorModel em = model(sc.effector, project_root);
  const sim::SceneModel scene(holdScene(sc, project_root));
  const std::unique_ptr<sim::World> world_ptr = scene.build();
  sim::World& world = *world_ptr;
  HoldRecord record;
  try {
    sim::Body& object = world.body("object");
    sim::Body& effector = world.body("effector");
    Mount mount(world, effector,
                sim::fixedTransform(scene.urdf("effector"), em.mount_link, em.tcp_link));
    const Pose pre = pregraspPose(sc, em);
    std::unique_ptr<sim::ParallelGripperController> gripper;
    std::unique_ptr<sim::UnderactuatedHandController> hand;
    if (sc.effector == Effector::kGripper) {
      gripper = std::make_unique<sim::ParallelGripperController>(
          world, effector, "gripper_left_finger_joint", "gripper_right_finger_joint");
      gripper->open(sc.gripper_opening);
    } else {
      hand = std::make_unique<sim::UnderactuatedHandController>(
          world, effector, sim::UnderactuatedHandController::hey5Actuators(), sc.hand);
    }
    world.stepFor(0.5);  // the object settles on the table
    const Pose object_start = object.linkPose(-1);
    tracePhase(sc.trace, "settle", world, object, object_start);

    straightLine(world, mount, pre, sc.grasp, sc.approach_speed);
    tracePhase(sc.trace, "approach", world, object, object_start);
    const Pose object_before_close = object.linkPose(-1);
    if (gripper) gripper->close();
    if (hand) hand->close();
    world.stepFor(sc.close_time);
    tracePhase(sc.trace, "close", world, object, object_start);
    const double pushed =
        (object.linkPose(-1).translation() - object_before_close.translation()).norm();
    if (world.contacts("object", "effector").empty()) {
      record.reason = pushed > 0.02 ? "squeezed out" : "missed";
      record.detail = fmt::format(
          "no contact after closing; the object moved {:.1f} mm while closing", 1000 * pushed);
    } else {
      const Pose lifted = shifted(sc.grasp, Eigen::Vector3d(0, 0, sc.lift));
      straightLine(world, mount, sc.grasp, lifted, sc.lift_speed);
      tracePhase(sc.trace, "lift", world, object, object_start);
      HoldJudge judge(sc.judge, sc.table_height, "object", "effector");
      auto tcp = [&] { return effector.linkPose(em.tcp_link); };
      record = watchHold(judge, world, object, tcp,
                         [&] { return gripper ? gripper->gripForce() : 0.0; });
    }
  } catch (const sim::SimulationError& e) {
    record = simulationErrorRecord(e);
  }
  stampRecord(record, world, wall_start);
  return record;
}

}  // namespace orangesim::experiment
