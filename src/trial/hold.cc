#include "trial/hold.h"

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/free_effector.h"
#include "sim/gripper_controller.h"
#include "sim/world.h"
#include "trial/execution.h"

namespace orangesim::trial {
namespace {

using scene::Effector;

Pose pregraspPose(const HoldScenario& sc, const scene::EffectorModel& em) {
  return shifted(sc.grasp, -sc.pregrasp * (sc.grasp.rotation() * em.approach_axis));
}

// The free effector's fingers: the gripper's motors or the hand's tendons.
struct Fingers {
  std::unique_ptr<sim::ParallelGripperController> gripper;
  std::unique_ptr<sim::UnderactuatedHandController> hand;
};

Fingers openFingers(const HoldScenario& sc, sim::World& world, sim::Body& effector) {
  Fingers f;
  if (sc.effector == Effector::kGripper) {
    f.gripper = std::make_unique<sim::ParallelGripperController>(
        world, effector, scene::kLeftFingerJoint, scene::kRightFingerJoint);
    f.gripper->setForceLimit(sc.gripper_force);
    f.gripper->open(sc.gripper_opening);
  } else {
    f.hand = std::make_unique<sim::UnderactuatedHandController>(
        world, effector, sim::UnderactuatedHandController::hey5ActuatorsOf(effector), sc.hand);
  }
  return f;
}

// Settle, approach, then the execution sequence: close, lift, the judge's hold.
HoldRecord holdOnce(const HoldScenario& sc, const scene::EffectorModel& em,
                    const sim::SceneModel& scene, sim::World& world) {
  sim::Body& object = world.body("object");
  sim::Body& effector = world.body("effector");
  scene::Mount mount(world, effector,
                     sim::fixedTransform(scene.urdf("effector"), em.mount_link, em.tcp_link));
  const Fingers fingers = openFingers(sc, world, effector);
  world.stepFor(0.5);  // the object settles on the table
  const Eigen::Vector3d object_start = object.linkPose(-1).translation();
  auto trace = [&](const char* phase) {
    if (sc.trace) tracePhase(world, object, phase, object_start, effector.linkPose(em.tcp_link));
  };
  trace("settle");
  scene::straightLine(world, mount, pregraspPose(sc, em), sc.grasp, sc.approach_speed);
  trace("approach");

  GraspSequence g;
  g.effector_body = "effector";
  g.close = [&] {
    if (fingers.gripper) fingers.gripper->close();
    if (fingers.hand) fingers.hand->close();
  };
  g.close_time = sc.close_time;
  g.after_close = [&](const Closing& c) -> std::optional<Verdict> {
    trace("close");
    if (c.touching) return std::nullopt;
    return Verdict{false, c.pushed > 0.02 ? "squeezed out" : "missed",
                   fmt::format("no contact after closing; the object moved {:.1f} mm while closing",
                               1000 * c.pushed)};
  };
  g.lift = [&] {
    scene::straightLine(world, mount, sc.grasp, shifted(sc.grasp, Eigen::Vector3d(0, 0, sc.lift)),
                        sc.lift_speed);
    trace("lift");
  };
  const HoldWatch watch{sc.judge, sc.table_height, "effector",
                        [&] { return effector.linkPose(em.tcp_link); },
                        [&] { return fingers.gripper ? fingers.gripper->gripForce() : 0.0; }};
  return executeAndHold(world, object, g, watch);
}

}  // namespace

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

namespace {

// The effector's model: the shipped one, or the variant of the scenario's morphology.
scene::EffectorModel holdEffector(const HoldScenario& sc, const std::string& project_root) {
  scene::EffectorModel em = scene::effectorModel(sc.effector, project_root);
  if (!sc.effector_variant.empty()) {
    em.urdf = sc.effector_variant;
  } else if (!sc.morphology.isDefault()) {
    throw Error(sc.name + ": the hold changes the effector's morphology but has no variant of it");
  }
  return em;
}

std::string holdObject(const HoldScenario& sc) {
  if (!sc.object_variant.empty()) return sc.object_variant;
  if (sc.object_scale != 1.0)
    throw Error(sc.name + ": the hold scales the object but has no variant of it");
  return sc.object_urdf;
}

}  // namespace

sim::SceneDescription holdScene(const HoldScenario& sc, const std::string& project_root) {
  const scene::EffectorModel em = holdEffector(sc, project_root);
  sim::SceneDescription d;
  d.physics = sc.physics;
  sim::SceneBox table = sim::sceneBox("table", sc.table_size, Pose::Identity(), sc.table_friction);
  table.pose.translate(Eigen::Vector3d(sc.table_center.x(), sc.table_center.y(),
                                       sc.table_height - sc.table_size.z() / 2));
  d.boxes.push_back(table);
  d.bodies.push_back(
      sim::sceneBody("object", holdObject(sc), sc.object_pose, false, sc.object_friction));
  d.bodies.back().properties = sc.object_properties;
  sim::SceneBody effector = sim::sceneBody("effector", em.urdf, Pose::Identity(), true);
  const auto q =
      scene::mountJoints(pregraspPose(sc, em),
                         sim::fixedTransform(sim::loadUrdf(em.urdf), em.mount_link, em.tcp_link));
  for (int i = 0; i < 6; ++i)
    effector.joints[scene::mountJointNames()[std::size_t(i)]] = q[static_cast<std::size_t>(i)];
  if (sc.effector == Effector::kGripper) {
    effector.joints[scene::kLeftFingerJoint] = sc.gripper_opening;
    effector.joints[scene::kRightFingerJoint] = sc.gripper_opening;
  }
  d.bodies.push_back(effector);
  for (sim::SceneBody& b : d.bodies) {
    const auto it = sc.contacts.find(b.name);
    if (it != sc.contacts.end()) b.contacts = it->second;
  }
  if (sc.effector_friction >= 0) {
    const sim::UrdfFile urdf = sim::loadUrdf(em.urdf);  // kept alive while its links are read
    std::vector<std::string> links;
    for (const auto& [name, link] : urdf.model->links_) links.push_back(name);
    scene::setEffectorFriction(sc.effector, links, sc.effector_friction, d.bodies.back().contacts);
  }
  return d;
}

HoldRecord runHold(const HoldScenario& sc, const std::string& project_root) {
  const auto wall_start = std::chrono::steady_clock::now();
  const scene::EffectorModel em = holdEffector(sc, project_root);
  const sim::SceneModel scene(holdScene(sc, project_root));
  const std::unique_ptr<sim::World> world = scene.build();
  return recordHold(*world, wall_start, [&] { return holdOnce(sc, em, scene, *world); });
}

}  // namespace orangesim::trial
