#include "trial/robot_trial.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "core/clock.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "core/units.h"
#include "plan/cartesian_path.h"
#include "scene/robot_scene.h"
#include "sim/gripper_controller.h"
#include "sim/joint_controller.h"
#include "sim/scene.h"
#include "trial/arm_motion.h"
#include "trial/execution.h"
#include "trial/pictures.h"

namespace orangesim::trial {
namespace {

using Clock = std::chrono::steady_clock;
using scene::Effector;
namespace names = scene::robot;

Effector otherArm(Effector e) {
  return e == Effector::kGripper ? Effector::kHand : Effector::kGripper;
}

// A trial's random draws: where the object stands, how it is turned, the planner's seed.
struct TrialDraw {
  Eigen::Vector2d xy;
  double yaw = 0;
  std::uint64_t plan_seed = 0;
  std::uint64_t noise_seed = 0;  // the head camera's sensor errors
};

TrialDraw drawTrial(const RobotTrialScenario& sc, std::uint64_t seed, int trial) {
  // The trial's random stream comes from its object, arm and number (FNV-1a of the names), so
  // adding objects or trials leaves the others' draws as they were.
  // (Its starting value is not FNV's standard offset; kept, so that every seed draws as before.)
  const std::uint64_t stream =
      fnv1a(sc.object_id + "/" + scene::armName(sc.arm), 1469598103934665603ull);
  Rng rng = streamRng(seed, stream * 4096 + std::uint64_t(trial));
  TrialDraw d;
  d.xy = sc.object_position + Eigen::Vector2d(uniform(rng, -sc.position_noise, sc.position_noise),
                                              uniform(rng, -sc.position_noise, sc.position_noise));
  d.yaw = sc.random_yaw ? uniform(rng, -kPi, kPi) : sc.object_yaw;
  d.plan_seed = rng();
  d.noise_seed = rng();
  return d;
}

// The robot at its table with the trial's object on it. The idle arm and its effector hold still
// through the trial: built rigid at the home posture (fingers and phalanges open), they cost the
// solver nothing. Unless the other arm's grasps are checked too, whose planning moves it.
sim::SceneDescription trialScene(const scene::RobotModel& robot, const std::string& root,
                                 const RobotTrialScenario& sc, const TrialDraw& draw) {
  sim::SceneDescription d =
      scene::robotAtTable(robot, sc.table_height, robot.homePosture(), sc.physics);
  if (!sc.other_arm)
    for (const std::string& j : robot.armAndEffectorJoints(otherArm(sc.arm)))
      d.bodies.front().locked_joints.insert(j);
  std::string object = scene::objectUrdfPath(root, sc.object_id);
  if (const auto it = sc.object_variants.find(sc.object_id); it != sc.object_variants.end()) {
    object = it->second;
  } else if (sc.object_scale != 1.0) {
    throw Error(sc.object_id + ": the trial scales the object but has no variant of it");
  }
  d.bodies.push_back(scene::objectOnTable(object, draw.xy.x(), draw.xy.y(), draw.yaw,
                                          sc.table_height, sc.object_friction));
  d.bodies.back().properties = sc.object_properties;
  if (sc.effector_friction >= 0) {
    std::vector<std::string> links;
    for (const auto& [name, link] : robot.urdf().model->links_) links.push_back(name);
    scene::setEffectorFriction(sc.arm, links, sc.effector_friction, d.bodies.front().contacts);
  }
  return d;
}

}  // namespace

// One trial's stages, on the trial's own world.
struct RobotTrials::Stages {
  const scene::RobotModel& model;
  const RobotTrialScenario& sc;
  sim::World& world;
  sim::Body& robot;
  sim::Body& object;
  RobotTrialRecord& record;
  // With sc.trace: called after each phase of the execution (a picture of it).
  std::function<void(const std::string& phase)> on_phase;

  // The servoed joints that move in this trial's world: the idle arm's are locked (run()).
  std::vector<std::string> servoed() const {
    std::vector<std::string> joints;
    for (const std::string& j : model.servoedJoints())
      if (robot.joint(j).moves()) joints.push_back(j);
    return joints;
  }
  // Whether the arm carrying `e`, and so `e` itself, moves: run() locks them together.
  bool moves(Effector e) const {
    return robot.joint(model.armAndEffectorJoints(e).front()).moves();
  }

  // The head turns to the object, and everything holds still while it settles.
  void settle() {
    const double torso = robot.jointPosition(names::kTorsoJoint);
    const auto [pan, tilt] = model.headAt(torso, object.worldBounds().center());
    robot.resetJoint(names::kHeadPanJoint, pan);
    robot.resetJoint(names::kHeadTiltJoint, tilt);
    sim::JointPositionController servos(world, robot, servoed());
    std::optional<sim::ParallelGripperController> gripper;
    if (moves(Effector::kGripper))
      gripper.emplace(world, robot, scene::kLeftFingerJoint, scene::kRightFingerJoint);
    if (gripper) gripper->setForceLimit(sc.gripper_force);
    world.stepFor(sc.settle_time);
  }

  // What the camera's ray through a pixel meets first in the world (BinCandidate::sees).
  std::string seenAt(const DepthView& view, const grasp::GraspRect& rect) const {
    const Eigen::Vector3d eye = view.camera.worldFromOptical().translation();
    const Eigen::Vector3d ahead = view.camera.deproject(rect.center.col, rect.center.row, 1.0);
    const std::optional<sim::RayHit> hit = world.firstHit(eye, eye + 5.0 * (ahead - eye));
    if (!hit) return "";
    if (hit->body == names::kBody) return "robot/" + hit->link;
    return hit->body;
  }

  // Each grasp in 3-D for each arm, and what each arm can make of it; the motion of the executing
  // arm's best feasible grasp.
  std::optional<ArmMotion> choose(const DepthView& view,
                                  const std::vector<grasp::DecodedGrasp>& proposals,
                                  std::uint64_t plan_seed) {
    plan::CollisionChecker checker(world, names::kBody, sc.collision);
    std::map<Effector, plan::JointVector> home;
    for (Effector arm : {Effector::kGripper, Effector::kHand}) {
      const plan::KinematicChain& chain = model.armChain(arm);
      plan::JointVector q(chain.dof());
      for (int k = 0; k < chain.dof(); ++k)
        q[k] = robot.jointPosition(chain.joints()[std::size_t(k)].name);
      home[arm] = q;
    }
    const ReachSettings reach{sc.lift, sc.planning};
    std::optional<ArmMotion> chosen;
    for (const grasp::DecodedGrasp& g : proposals) {
      BinCandidate c;
      c.bin = g.bin;
      c.rect = g.rect;
      c.score = g.score;
      c.sees = seenAt(view, g.rect);
      // The executing arm's placement is the candidate's record; the other arm's feasibility is
      // judged on its own placement.
      const bool below_chosen = chosen.has_value();
      std::vector<Effector> arms{sc.arm};
      if (sc.other_arm) arms.push_back(otherArm(sc.arm));
      for (Effector arm : arms) {
        const ArmGraspSettings& gs = sc.grasp.at(arm);
        std::string why_not;
        const std::optional<PlacedGrasp> placed =
            placeForArm(g.rect, view.depth, view.camera, gs, sc.table_height, why_not);
        if (!placed) {
          c.arms[arm].why_not = why_not;
          continue;
        }
        if (arm == sc.arm) {
          c.placed = true;
          c.tcp = placed->tcp;
          c.opening = placed->opening;
        }
        if (below_chosen && !sc.check_all) continue;
        ArmMotion m;
        const bool wanted = arm == sc.arm && !chosen;
        c.arms[arm] = checkFeasibility(model, arm, placed->tcp, gs, reach, checker, home[arm],
                                       plan_seed, wanted ? &m : nullptr);
        if (wanted && c.arms[arm].feasible) {
          chosen = m;
          record.executed_bin = c.bin;
          record.executed_candidate = int(record.candidates.size());
        }
      }
      record.candidates.push_back(c);
    }
    return chosen;
  }

  void noFeasibleGrasp() {
    bool any_plan_failure = false;
    for (const BinCandidate& c : record.candidates)
      if (c.arms.count(sc.arm) && c.arms.at(sc.arm).why_not.rfind("plan_failed", 0) == 0)
        any_plan_failure = true;
    record.reason = any_plan_failure ? "plan_failed" : "no_feasible_grasp";
    record.detail = record.candidates.empty()
                        ? "the proposer gave no grasp"
                        : fmt::format("none of the {} grasps is feasible for the {} arm",
                                      record.candidates.size(), scene::armName(sc.arm));
  }

  // An object under the table top has been pushed off it (by the approach or the closing) and
  // lies on the floor: a physical failure, told apart from the solver throwing it. Closing
  // fingers move an object by centimetres; half a metre is the solver throwing it.
  std::optional<Verdict> afterClose(const Closing& c) const {
    const double below_table = sc.table_height - object.lowestZ();
    if (below_table > 0.05) {
      const Eigen::Vector3d now = object.linkPose(-1).translation();
      return Verdict{false, "knocked_off",
                     fmt::format("the arm pushed the object off the table: it lies at ({:.2f}, "
                                 "{:.2f}, {:.2f}) m, {:.2f} m from where it stood",
                                 now.x(), now.y(), now.z(), (now - record.object_position).norm())};
    }
    if (!(c.pushed < 0.5))
      return Verdict{false, "sim_error",
                     fmt::format("the object flew {:.2f} m while the fingers closed", c.pushed)};
    if (!c.touching)
      return Verdict{false, "missed",
                     fmt::format("no finger touches the object after closing; it moved {:.1f} mm "
                                 "while closing",
                                 1000 * c.pushed)};
    return std::nullopt;
  }

  // With sc.trace, a line on the log for a phase of the execution, and its picture.
  void trace(const char* phase) const {
    if (!sc.trace) return;
    tracePhase(world, object, phase, record.object_position, robot.linkPose(scene::tcpLink(sc.arm)),
               fmt::format("{} {} trial {}", sc.object_id, scene::armName(sc.arm), record.trial));
    if (on_phase) on_phase(phase);
  }

  // The plan to the pre-grasp, the approach, then the execution sequence: close, lift, hold.
  void execute(const ArmMotion& m, const BinCandidate& c) {
    const Effector arm = sc.arm;
    const plan::KinematicChain& chain = model.armChain(arm);
    sim::JointPositionController servos(world, robot, servoed());
    std::optional<sim::ParallelGripperController> gripper;
    const double per_finger = std::clamp(c.opening / 2, 0.0, model.gripperStroke());
    if (arm == Effector::kGripper)
      gripper.emplace(world, robot, scene::kLeftFingerJoint, scene::kRightFingerJoint);
    if (gripper) gripper->setForceLimit(sc.gripper_force);
    // Under the left arm's trials the hand stays open (locked, or its springs hold it open).
    std::optional<sim::UnderactuatedHandController> hand;
    if (moves(Effector::kHand))
      hand.emplace(world, robot, sim::UnderactuatedHandController::hey5ActuatorsOf(robot), sc.hand);
    // The gripper travels closed (as the planner saw it) and opens at the pre-grasp.
    followTrajectory(world, servos, chain, plan::timePath(chain, m.to_pregrasp, sc.speed_fraction),
                     1.0);
    if (gripper) {
      gripper->open(per_finger);
      world.stepFor(per_finger / 0.05 + 0.1);  // the fingers' 0.05 m/s
    }
    trace("pregrasp");
    followTrajectory(world, servos, chain,
                     plan::evenlyTimed(m.approach, m.approach_length / sc.approach_speed), 0.5);
    trace("approach");
    GraspSequence g;
    g.effector_body = names::kBody;
    g.counts = [arm](const std::string& link) { return scene::isEffectorLink(arm, link); };
    g.close = [&] {
      if (gripper) gripper->close();
      if (hand && arm == Effector::kHand) hand->close();
    };
    g.close_time = sc.close_time;
    g.after_close = [&](const Closing& closing) {
      trace("close");
      return afterClose(closing);
    };
    g.lift = [&] {
      followTrajectory(world, servos, chain, plan::evenlyTimed(m.lift, sc.lift / sc.lift_speed),
                       1.0);
      trace("lift");
    };
    g.judge = [&] {
      HoldJudge judge(sc.judge, sc.table_height, scene::kObjectBody, names::kBody);
      const std::string tip = scene::tcpLink(arm);
      record.hold = watchHold(
          judge, world, object, [&] { return robot.linkPose(tip); },
          [&] { return gripper ? gripper->gripForce() : 0.0; });
      trace("hold");
      const std::string& r = record.hold.reason;
      return Verdict{record.hold.held,
                     r == "held"      ? "held"
                     : r == "dropped" ? "dropped"
                                      : "slipped",
                     record.hold.detail};
    };
    const Execution e = executeGrasp(world, object, g);
    record.success = e.verdict.success;
    record.reason = e.verdict.reason;
    record.detail = e.verdict.detail;
  }
};

std::function<void(const std::string&)> RobotTrials::phasePictures(const RobotTrialScenario& sc,
                                                                   const sim::World& world,
                                                                   const RobotTrialRecord& record,
                                                                   TrialImages& images) {
  const double side = sc.arm == Effector::kGripper ? 1.0 : -1.0;
  return [this, &world, &record, &images, side](const std::string& phase) {
    const Eigen::Vector3d above = record.object_position + Eigen::Vector3d(0, 0, 0.05);
    images.phases.emplace_back(phase, closeUp(*side_, world, above, side));
  };
}

void RobotTrials::drawPictures(const RobotTrialRecord& record, const sim::World& world,
                               TrialImages& images) {
  if (!images.head_depth.empty()) {
    std::vector<DrawnGrasp> drawn;
    for (std::size_t i = 0; i < record.candidates.size(); ++i)
      drawn.push_back({record.candidates[i].rect, record.candidates[i].bin,
                       int(i) == record.executed_candidate});
    images.grasps = drawGraspsOnDepth(images.head_depth, drawn);
  }
  images.final_frame = sideView(*side_, world);
}

RobotTrials::RobotTrials(std::shared_ptr<const scene::RobotModel> robot,
                         const std::string& project_root, std::unique_ptr<GraspProposer> proposer,
                         bool pictures)
    : robot_(std::move(robot)), root_(project_root), proposer_(std::move(proposer)) {
  head_ = std::make_unique<render::DepthCamera>(render::astraIntrinsics());
  if (pictures) side_ = makeSideCamera();
}

RobotTrials::~RobotTrials() = default;
RobotTrials::RobotTrials(RobotTrials&&) noexcept = default;
RobotTrials& RobotTrials::operator=(RobotTrials&&) noexcept = default;

RobotTrialRecord RobotTrials::run(const RobotTrialScenario& sc, std::uint64_t seed, int trial,
                                  TrialImages* images) {
  if (images && !side_) throw Error("robot trial: pictures asked for of trials made without them");
  const auto wall_start = Clock::now();
  RobotTrialRecord record;
  record.scenario = sc.name;
  record.object = sc.object_id;
  record.arm = sc.arm;
  record.seed = seed;
  record.trial = trial;
  const TrialDraw draw = drawTrial(sc, seed, trial);
  record.object_yaw = draw.yaw;
  const std::unique_ptr<sim::World> world =
      sim::SceneModel(trialScene(*robot_, root_, sc, draw)).build();
  try {
    Stages s{*robot_, sc,     *world, world->body(names::kBody), world->body(scene::kObjectBody),
             record,  nullptr};
    if (images && sc.trace) s.on_phase = phasePictures(sc, *world, record, *images);
    s.settle();
    record.object_position = s.object.linkPose(-1).translation();
    record.settle_seconds = secondsSince(wall_start);

    auto t = Clock::now();
    const DepthView view = captureView(*head_, *world, s.robot.linkPose(names::kCameraLink),
                                       sc.camera_noise, draw.noise_seed);
    if (images) images->head_depth = view.depth;
    record.render_seconds = secondsSince(t);
    t = Clock::now();
    const std::vector<grasp::DecodedGrasp> proposals = rankedProposals(*proposer_, view);
    record.propose_seconds = secondsSince(t);

    t = Clock::now();
    const std::optional<ArmMotion> chosen = s.choose(view, proposals, draw.plan_seed);
    record.plan_seconds = secondsSince(t);

    t = Clock::now();
    if (!chosen) {
      s.noFeasibleGrasp();
    } else {
      s.execute(*chosen, record.candidates[std::size_t(record.executed_candidate)]);
    }
    record.execute_seconds = secondsSince(t);
  } catch (const sim::SimulationError& e) {
    record.success = false;
    record.reason = "sim_error";
    record.detail = e.what();
  }
  record.sim_seconds = world->time();
  if (images) drawPictures(record, *world, *images);
  record.wall_seconds = secondsSince(wall_start);
  return record;
}

}  // namespace orangesim::trial
