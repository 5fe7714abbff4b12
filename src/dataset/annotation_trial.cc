#include "dataset/annotation_trial.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/free_effector.h"
#include "sim/gripper_controller.h"
#include "trial/execution.h"

namespace orangesim::dataset {
namespace {

using scene::kLeftFingerJoint;
using scene::kRightFingerJoint;

bool isFinger(const std::string& link) { return link.find("finger") != std::string::npos; }

}  // namespace

sim::WorldSettings annotationPhysics() {
  sim::WorldSettings w;
  w.solver_iterations = 15;
  return w;
}

sim::SceneDescription planeScene(const TrialScene& scene, const sim::WorldSettings& physics) {
  sim::SceneDescription d;
  d.physics = physics;
  if (const auto& t = scene.table) {
    constexpr double kThickness = 0.05;
    Pose top = Pose::Identity();
    top.translation() = Eigen::Vector3d(t->center.x(), t->center.y(), -kThickness / 2);
    top.linear() = Eigen::AngleAxisd(t->yaw, Eigen::Vector3d::UnitZ()).matrix();
    d.boxes.push_back(sim::sceneBox("table", Eigen::Vector3d(t->size.x(), t->size.y(), kThickness),
                                    top, scene.plane_friction));
    d.boxes.push_back(sim::sceneBox("floor", Eigen::Vector3d(10, 10, 0.1),
                                    Pose(Eigen::Translation3d(0, 0, -t->height - 0.05))));
  } else {
    d.boxes.push_back(sim::sceneBox("plane", Eigen::Vector3d(2, 2, 0.1),
                                    Pose(Eigen::Translation3d(0, 0, -0.05)), scene.plane_friction));
  }
  d.bodies.push_back(sim::sceneBody("object", scene.object_urdf, scene.object_pose));
  return d;
}

struct GraspTrials::Jaw {
  scene::EffectorModel effector;
  std::unique_ptr<sim::SceneModel> scene;
  Pose mount_to_tcp = Pose::Identity();
  // The pre-check's world, never stepped: built on the first GraspTrials::reach, which only the
  // candidate log asks for.
  std::unique_ptr<sim::World> probe;
};

GraspTrials::GraspTrials(const TrialScene& scene, const std::string& root,
                         const GraspTrialSettings& settings, const std::vector<int>& jaws_cm)
    : settings_(settings), scene_(scene) {
  for (int jaw : jaws_cm) {
    if (jaws_.count(jaw)) continue;
    auto j = std::make_unique<Jaw>();
    j->effector = scene::effectorModel(scene::Effector::kGripper, root, jaw);
    sim::SceneDescription d = planeScene(scene, settings.physics);
    d.bodies.push_back(sim::sceneBody("effector", j->effector.urdf, Pose::Identity(), true));
    j->scene = std::make_unique<sim::SceneModel>(d);
    j->mount_to_tcp = sim::fixedTransform(j->scene->urdf("effector"), j->effector.mount_link,
                                          j->effector.tcp_link);
    jaws_[jaw] = std::move(j);
  }
}

GraspTrials::~GraspTrials() = default;

namespace {

// After the lift: the object must have risen (its centre of mass from `z0`), then go with the
// gripper along the carry and be put down at the new place.
trial::Verdict carryAndPlace(sim::World& world, scene::Mount& mount,
                             sim::ParallelGripperController& gripper, const sim::Body& object,
                             const GraspTrialSettings& s, const trial::PlacedGrasp& g,
                             const Eigen::Vector3d& start, double z0, double per_finger,
                             TrialOutcome& out) {
  out.lifted = object.centerOfMass(-1).z() - z0;
  if (out.lifted < s.min_lift * s.lift)
    return {false, "not lifted",
            fmt::format("the object rose {:.1f} mm of {:.0f}", 1000 * out.lifted, 1000 * s.lift)};
  const Pose up = shifted(g.tcp, Eigen::Vector3d(0, 0, s.lift));
  const Eigen::Vector3d carry(s.carry, 0, 0);
  const Pose away = shifted(up, carry);
  scene::straightLine(world, mount, up, away, s.speed, 4);
  const double carried = object.linkPose(-1).translation().x() - start.x();
  // Down to 5 mm above where it was picked, so that an object that slipped in the fingers is
  // not pressed into the plane.
  const Pose down = shifted(g.tcp, carry + Eigen::Vector3d(0, 0, 0.005));
  scene::straightLine(world, mount, away, down, s.speed, 4);
  gripper.open(per_finger);
  world.stepFor(s.release_time);
  const Eigen::Vector3d end = object.linkPose(-1).translation();
  out.place_error = (end - (start + carry)).head<2>().norm();
  if (carried < s.carry - s.place_tolerance)
    return {false, "dropped",
            fmt::format("the object went {:.0f} mm of the {:.0f} mm carry", 1000 * carried,
                        1000 * s.carry)};
  if (out.place_error > s.place_tolerance)
    return {false, "not at the place",
            fmt::format("{:.0f} mm from the place", 1000 * out.place_error)};
  return {true, "success", ""};
}

// Puts the gripper at the pre-grasp with its fingers open `per_finger`.
void placeGripper(sim::Body& effector, const Pose& mount_to_tcp, const Pose& pre,
                  double per_finger) {
  const auto q = scene::mountJoints(pre, mount_to_tcp);
  for (std::size_t i = 0; i < 6; ++i) effector.resetJoint(scene::mountJointNames()[i], q[i]);
  effector.resetJoint(kLeftFingerJoint, per_finger);
  effector.resetJoint(kRightFingerJoint, per_finger);
}

}  // namespace

GraspTrials::Jaw& GraspTrials::jaw(int jaw_cm, const char* what) const {
  const auto it = jaws_.find(jaw_cm);
  if (it == jaws_.end())
    throw Error(fmt::format("{}: no gripper with {} cm jaws was prepared", what, jaw_cm));
  return *it->second;
}

GraspTrials::Reach GraspTrials::reach(const trial::PlacedGrasp& g, int jaw_cm) const {
  Jaw& jaw = this->jaw(jaw_cm, "grasp pre-check");
  if (!jaw.probe) jaw.probe = jaw.scene->build();
  sim::World& world = *jaw.probe;
  sim::Body& effector = world.body("effector");
  constexpr double kNear = 0.003, kApproachStep = 0.005, kFingerStep = 0.002;
  const double per_finger = std::clamp(g.opening / 2, 0.0, scene::kGripperStroke);
  const Eigen::Vector3d back =
      -settings_.pregrasp * (g.tcp.rotation() * jaw.effector.approach_axis);
  auto distance = [&](const Pose& tcp, double finger) {
    placeGripper(effector, jaw.mount_to_tcp, tcp, finger);
    return world.nearestDistance("effector", "object", kNear);
  };
  Reach r;
  r.approach_clearance = std::numeric_limits<double>::infinity();
  const int approach_steps = int(std::ceil(settings_.pregrasp / kApproachStep));
  for (int k = 0; k <= approach_steps; ++k)
    if (const auto d =
            distance(shifted(g.tcp, back * (1.0 - double(k) / approach_steps)), per_finger))
      r.approach_clearance = std::min(r.approach_clearance, *d);
  r.touchable = std::isfinite(r.approach_clearance);
  const int finger_steps = int(std::ceil(per_finger / kFingerStep));
  for (int k = 1; k <= finger_steps && !r.touchable; ++k)
    r.touchable = distance(g.tcp, per_finger * (1.0 - double(k) / finger_steps)).has_value();
  return r;
}

TrialOutcome GraspTrials::run(const trial::PlacedGrasp& g, int jaw_cm) const {
  const Jaw& jaw = this->jaw(jaw_cm, "grasp trial");
  const GraspTrialSettings& s = settings_;
  const std::unique_ptr<sim::World> world = jaw.scene->build();
  TrialOutcome out;
  try {
    sim::Body& object = world->body("object");
    sim::Body& effector = world->body("effector");
    const Pose pre = shifted(g.tcp, -s.pregrasp * (g.tcp.rotation() * jaw.effector.approach_axis));
    const double per_finger = std::clamp(g.opening / 2, 0.0, scene::kGripperStroke);
    placeGripper(effector, jaw.mount_to_tcp, pre, per_finger);
    scene::Mount mount(*world, effector, jaw.mount_to_tcp);
    mount.moveTo(pre);
    sim::ParallelGripperController gripper(*world, effector, kLeftFingerJoint, kRightFingerJoint);
    gripper.open(per_finger);
    const Eigen::Vector3d start = object.linkPose(-1).translation();
    scene::straightLine(*world, mount, pre, g.tcp, s.approach_speed, 4);

    trial::GraspSequence seq;
    seq.effector_body = "effector";
    seq.close = [&] { gripper.close(); };
    seq.close_time = s.close_time;
    // Until the fingers stop (5 mm/s for 50 ms) or the time is up.
    seq.finger_position = [&] { return gripper.fingerPosition(); };
    seq.counts = isFinger;
    seq.after_close = [&](const trial::Closing& c) -> std::optional<trial::Verdict> {
      if (c.touching) return std::nullopt;
      return trial::Verdict{false, "missed",
                            fmt::format("no finger touches the object after closing (opening "
                                        "{:.1f} mm)",
                                        2000 * gripper.fingerPosition())};
    };
    double z0 = 0;
    seq.lift = [&] {
      z0 = object.centerOfMass(-1).z();
      scene::straightLine(*world, mount, g.tcp, shifted(g.tcp, Eigen::Vector3d(0, 0, s.lift)),
                          s.speed, 4);
    };
    seq.judge = [&] {
      return carryAndPlace(*world, mount, gripper, object, s, g, start, z0, per_finger, out);
    };
    const trial::Execution e = trial::executeGrasp(*world, object, seq);
    out.success = e.verdict.success;
    out.reason = e.verdict.reason;
    out.detail = e.verdict.detail;
  } catch (const sim::SimulationError& e) {
    out = TrialOutcome{};
    out.reason = "sim error";
    out.detail = e.what();
  }
  out.steps = std::lround(world->time() / world->settings().time_step);
  out.solver_iterations = world->meanSolverIterations();
  return out;
}

}  // namespace orangesim::dataset
