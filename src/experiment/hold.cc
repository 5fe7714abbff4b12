#include "experiment/hold.h"

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/log.h"
#include "sim/gripper_controller.h"
#include "sim/world.h"

namespace orangesim::experiment {
namespace {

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

Pose pregraspPose(const HoldScenario& sc, const EffectorModel& em) {
  return shifted(sc.grasp, -sc.pregrasp * (sc.grasp.rotation() * em.approach_axis));
}

}  // namespace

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
  const EffectorModel em = effectorModel(sc.effector, project_root);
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
  for (int i = 0; i < 6; ++i)
    effector.joints[mountJointNames()[std::size_t(i)]] = q[static_cast<std::size_t>(i)];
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
  const EffectorModel em = effectorModel(sc.effector, project_root);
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
