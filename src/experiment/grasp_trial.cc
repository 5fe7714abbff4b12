#include "experiment/grasp_trial.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "experiment/free_effector.h"
#include "sim/gripper_controller.h"

namespace orangesim::experiment {
namespace {

const char* kLeft = "gripper_left_finger_joint";
const char* kRight = "gripper_right_finger_joint";
constexpr double kStroke = 0.045;  // m per finger (the URDF's joint limit)

bool fingerTouches(const sim::World& world) {
  for (const auto& c : world.contacts("object", "effector"))
    if (c.link_b.find("finger") != std::string::npos ||
        c.link_a.find("finger") != std::string::npos)
      return true;
  return false;
}

}  // namespace

struct GraspTrials::Jaw {
  EffectorModel effector;
  std::unique_ptr<sim::SceneModel> scene;
  Pose mount_to_tcp = Pose::Identity();
};

GraspTrials::GraspTrials(const TrialScene& scene, const std::string& root,
                         const GraspTrialSettings& settings, const std::vector<int>& jaws_cm)
    : settings_(settings), scene_(scene) {
  for (int jaw : jaws_cm) {
    if (jaws_.count(jaw)) continue;
    auto j = std::make_unique<Jaw>();
    j->effector = effectorModel(Effector::kGripper, root, jaw);
    sim::SceneDescription d;
    d.physics = settings.physics;
    d.boxes.push_back({"plane", Eigen::Vector3d(2, 2, 0.1), Pose(Eigen::Translation3d(0, 0, -0.05)),
                       scene.plane_friction});
    d.bodies.push_back({"object", scene.object_urdf, scene.object_pose, false, -1, {}, {}});
    d.bodies.push_back({"effector", j->effector.urdf, Pose::Identity(), true, -1, {}, {}});
    j->scene = std::make_unique<sim::SceneModel>(d);
    j->mount_to_tcp = sim::fixedTransform(j->scene->urdf("effector"), j->effector.mount_link,
                                          j->effector.tcp_link);
    jaws_[jaw] = std::move(j);
  }
}

GraspTrials::~GraspTrials() = default;

TrialOutcome GraspTrials::run(const GraspCandidate& c) const {
  const auto it = jaws_.find(c.jaw_cm);
  if (it == jaws_.end())
    throw Error(fmt::format("grasp trial: no gripper with {} cm jaws was prepared", c.jaw_cm));
  const Jaw& jaw = *it->second;
  const GraspTrialSettings& s = settings_;
  const std::unique_ptr<sim::World> world = jaw.scene->build();
  TrialOutcome out;
  try {
    sim::Body& object = world->body("object");
    sim::Body& effector = world->body("effector");
    const Eigen::Vector3d approach = c.tcp.rotation() * jaw.effector.approach_axis;
    const Pose pre = shifted(c.tcp, -s.pregrasp * approach);
    const auto q = mountJoints(pre, jaw.mount_to_tcp);
    for (std::size_t i = 0; i < 6; ++i) effector.resetJoint(mountJointNames()[i], q[i]);
    const double per_finger = std::clamp(c.opening / 2, 0.0, kStroke);
    effector.resetJoint(kLeft, per_finger);
    effector.resetJoint(kRight, per_finger);
    Mount mount(*world, effector, jaw.mount_to_tcp);
    mount.moveTo(pre);
    sim::ParallelGripperController gripper(*world, effector, kLeft, kRight);
    gripper.open(per_finger);
    const Eigen::Vector3d start = object.linkPose(-1).translation();

    straightLine(*world, mount, pre, c.tcp, s.approach_speed, 4);
    gripper.close();
    // Until the fingers stop (5 mm/s for 50 ms) or the time is up.
    const double dt = world->settings().time_step;
    const long close_steps = std::lround(s.close_time / dt);
    const int still_steps = std::max(1, int(std::lround(0.05 / dt)));
    double last = gripper.fingerPosition();
    for (long i = 0, still = 0; i < close_steps && still < still_steps; ++i) {
      world->step();
      const double p = gripper.fingerPosition();
      still = std::abs(p - last) < 0.005 * dt ? still + 1 : 0;
      last = p;
    }
    if (!fingerTouches(*world)) {
      out.reason = "missed";
      out.detail = fmt::format("no finger touches the object after closing (opening {:.1f} mm)",
                               2000 * gripper.fingerPosition());
    } else {
      const double z0 = object.centerOfMass(-1).z();
      const Pose up = shifted(c.tcp, Eigen::Vector3d(0, 0, s.lift));
      straightLine(*world, mount, c.tcp, up, s.speed, 4);
      out.lifted = object.centerOfMass(-1).z() - z0;
      if (out.lifted < s.min_lift * s.lift) {
        out.reason = "not lifted";
        out.detail =
            fmt::format("the object rose {:.1f} mm of {:.0f}", 1000 * out.lifted, 1000 * s.lift);
      } else {
        const Eigen::Vector3d carry(s.carry, 0, 0);
        const Pose away = shifted(up, carry);
        straightLine(*world, mount, up, away, s.speed, 4);
        const double carried = object.linkPose(-1).translation().x() - start.x();
        // Down to 5 mm above where it was picked, so that an object that slipped in the fingers
        // is not pressed into the plane.
        const Pose down = shifted(c.tcp, carry + Eigen::Vector3d(0, 0, 0.005));
        straightLine(*world, mount, away, down, s.speed, 4);
        gripper.open(per_finger);
        world->stepFor(s.release_time);
        const Eigen::Vector3d end = object.linkPose(-1).translation();
        out.place_error = (end - (start + carry)).head<2>().norm();
        if (carried < s.carry - s.place_tolerance) {
          out.reason = "dropped";
          out.detail = fmt::format("the object went {:.0f} mm of the {:.0f} mm carry",
                                   1000 * carried, 1000 * s.carry);
        } else if (out.place_error > s.place_tolerance) {
          out.reason = "not at the place";
          out.detail = fmt::format("{:.0f} mm from the place", 1000 * out.place_error);
        } else {
          out.success = true;
          out.reason = "success";
        }
      }
    }
  } catch (const sim::SimulationError& e) {
    out = TrialOutcome{};
    out.reason = "sim error";
    out.detail = e.what();
  }
  out.steps = std::lround(world->time() / world->settings().time_step);
  out.solver_iterations = world->meanSolverIterations();
  return out;
}

}  // namespace orangesim::experiment
