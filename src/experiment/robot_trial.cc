#include "experiment/robot_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "core/clock.h"
#include "core/error.h"
#include "core/rng.h"
#include "experiment/free_effector.h"
#include "experiment/hold.h"
#include "experiment/robot_scene.h"
#include "grasp/pictures.h"
#include "render/depth_camera.h"
#include "sim/gripper_controller.h"
#include "sim/joint_controller.h"
#include "sim/urdf_loader.h"

namespace orangesim::experiment {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kCameraLink = "head_camera_optical_frame";
const char* const kRoot = "base_footprint";
const char* const kLeftFinger = "gripper_left_finger_joint";
const char* const kRightFinger = "gripper_right_finger_joint";
constexpr double kStroke = 0.045;  // m per finger

using Clock = std::chrono::steady_clock;

const char* tipOf(Arm arm) {
  return arm == Arm::kLeft ? "gripper_grasping_frame" : "hand_grasping_frame";
}

// The links of an arm's end effector: what may touch the object during the final approach and
// what counts as touching it after closing. The hand's palm is among them: a power grasp closes
// with the palm on the object.
bool isEffectorLink(Arm arm, const std::string& link) {
  return arm == Arm::kLeft
             ? link.rfind("gripper_", 0) == 0 && link.find("finger") != std::string::npos
             : link.rfind("hand_", 0) == 0;
}

// The arm's TCP pose that executes a grasp given in the gripper's convention (x approach, y
// closing). The hand's grasp frame has the approach along y (out of the palm) and squeezes along
// x (fingers against the thumb), so its x takes the closing direction.
Pose effectorPose(Arm arm, const Pose& gripper_tcp, double palm_shift) {
  if (arm == Arm::kLeft) return gripper_tcp;
  const Eigen::Matrix3d g = gripper_tcp.rotation();
  Eigen::Matrix3d r;
  r.col(0) = g.col(1);
  r.col(1) = g.col(0);
  r.col(2) = r.col(0).cross(r.col(1));
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = gripper_tcp.translation() + palm_shift * r.col(0);
  return p;
}

Eigen::Vector3d approachAxis(Arm arm) {
  return arm == Arm::kLeft ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
}

// The same grasp turned half a turn about its approach: the gripper's fingers swap sides, the
// hand's thumb goes to the other side. Either may be the one the arm reaches.
Pose flipped(const Pose& gripper_tcp) {
  Pose p = gripper_tcp;
  p.linear() = gripper_tcp.rotation() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  return p;
}

// Joint positions along a straight TCP line from `from` to `to` (the chain at `start` is at
// `from`), one IK solution per centimetre seeded with the previous; none when a step has no
// solution or jumps (a flip of the arm, not a straight line).
std::optional<std::vector<plan::JointVector>> straightPath(const plan::KinematicChain& chain,
                                                           const plan::JointVector& start,
                                                           const Pose& from, const Pose& to) {
  const double length = (to.translation() - from.translation()).norm();
  const int steps = std::max(1, int(std::ceil(length / 0.01)));
  const Eigen::Quaterniond qa(from.rotation()), qb(to.rotation());
  plan::IkOptions ik;
  ik.restarts = 0;
  ik.iterations = 60;
  ik.max_solutions = 1;
  std::vector<plan::JointVector> path{start};
  for (int i = 1; i <= steps; ++i) {
    const double s = double(i) / steps;
    Pose target = Pose::Identity();
    target.linear() = qa.slerp(s, qb).toRotationMatrix();
    target.translation() = (1 - s) * from.translation() + s * to.translation();
    const plan::IkResult r = plan::solveIk(chain, target, path.back(), ik);
    if (!r.reached() || (r.solutions.front() - path.back()).cwiseAbs().maxCoeff() > 0.3)
      return std::nullopt;
    path.push_back(r.solutions.front());
  }
  return path;
}

// A path timed at a constant TCP speed: waypoints evenly spaced in time.
plan::Trajectory evenlyTimed(const std::vector<plan::JointVector>& path, double duration) {
  plan::Trajectory t;
  for (std::size_t i = 0; i < path.size(); ++i) {
    t.times.push_back(path.size() > 1 ? duration * double(i) / double(path.size() - 1) : 0);
    t.points.push_back(path[i]);
  }
  return t;
}

// What the arm does to execute a grasp, found while judging its feasibility.
struct Motion {
  std::vector<plan::JointVector> to_pregrasp;  // planned, home ... pre-grasp
  std::vector<plan::JointVector> approach;     // pre-grasp ... grasp, 1 cm steps
  std::vector<plan::JointVector> lift;         // grasp ... lifted
  double approach_length = 0;
};

}  // namespace

const char* toString(Arm arm) { return arm == Arm::kLeft ? "left" : "right"; }
const char* effectorOf(Arm arm) { return arm == Arm::kLeft ? "gripper" : "hand"; }

Arm parseArm(const std::string& name) {
  if (name == "left" || name == "gripper") return Arm::kLeft;
  if (name == "right" || name == "hand") return Arm::kRight;
  throw Error("unknown arm '" + name + "' (use left or gripper, right or hand)");
}

ArmGraspSettings defaultGraspSettings(Arm arm) {
  ArmGraspSettings s;
  if (arm == Arm::kLeft) {
    s.pregrasp = 0.20;
    // The dataset's protocol (the pads 2 cm past the surface, 5.5 cm of pad beyond the TCP), the
    // pads kept 1.2 cm above the table: beyond the planner's 1 cm margin.
    s.placement.plane_clearance = 0.012;
  } else {
    s.pregrasp = 0.10;
    s.min_pregrasp = 0.08;
    // The hand's grasp frame is 1 cm in front of the palm: 1 cm past the surface puts the palm
    // on it. The open fingers reach about 3 cm beyond the frame towards the object.
    s.placement.descent = 0.01;
    s.placement.pad_reach = 0.03;
    s.placement.max_opening = 0.2;
    s.placement.plane_clearance = 0.012;
    s.palm_shift = 0.015;
  }
  return s;
}

std::pair<double, double> headAt(const sim::UrdfFile& robot, double torso,
                                 const Eigen::Vector3d& target) {
  const plan::KinematicChain chain = plan::KinematicChain::fromUrdf(robot, kRoot, kCameraLink);
  plan::JointVector q = plan::JointVector::Zero(chain.dof());
  q[0] = torso;
  const plan::JointVector lo = chain.lowerLimits(), hi = chain.upperLimits();
  // The target's normalised image coordinates (x/z, y/z in the optical frame) go to zero.
  auto offset = [&](const plan::JointVector& v) {
    const Eigen::Vector3d p = chain.forward(v).inverse() * target;
    return Eigen::Vector2d(p.x() / std::max(p.z(), 1e-3), p.y() / std::max(p.z(), 1e-3));
  };
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d e = offset(q);
    if (e.norm() < 1e-6) break;
    Eigen::Matrix2d j;
    for (int k = 0; k < 2; ++k) {
      plan::JointVector d = q;
      d[k + 1] += 1e-6;
      j.col(k) = (offset(d) - e) / 1e-6;
    }
    const Eigen::Vector2d step = j.colPivHouseholderQr().solve(-e);
    for (int k = 0; k < 2; ++k) q[k + 1] = std::clamp(q[k + 1] + step[k], lo[k + 1], hi[k + 1]);
  }
  return {q[1], q[2]};
}

struct RobotTrials::Impl {
  std::string root;
  BinGraspProposer propose;
  sim::UrdfFile robot_urdf;
  std::map<Arm, plan::KinematicChain> chains;
  std::map<std::string, sim::UrdfFile> objects;
  std::unique_ptr<render::DepthCamera> head, side;

  const sim::UrdfFile& object(const std::string& id) {
    auto it = objects.find(id);
    if (it == objects.end())
      it = objects.emplace(id, sim::loadUrdf(objectUrdfPath(root, id))).first;
    return it->second;
  }

  ArmFeasibility evaluate(Arm arm, const Pose& grasp_tcp, const RobotTrialScenario& sc,
                          plan::CollisionChecker& checker, const plan::JointVector& home,
                          std::uint64_t seed, Motion* motion) const;
  void draw(const sim::World& world, const RobotTrialRecord& record, TrialImages& images);
  void execute(const RobotTrialScenario& sc, sim::World& world, sim::Body& robot, sim::Body& object,
               const Motion& motion, const BinCandidate& c, RobotTrialRecord& record) const;
};

RobotTrials::RobotTrials(const std::string& root, BinGraspProposer propose)
    : impl_(std::make_unique<Impl>()) {
  impl_->root = root;
  impl_->propose = std::move(propose);
  impl_->robot_urdf = sim::loadUrdf(robotUrdfPath(root));
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    impl_->chains.emplace(arm,
                          plan::KinematicChain::fromUrdf(impl_->robot_urdf, kRoot, tipOf(arm)));
  impl_->head = std::make_unique<render::DepthCamera>(render::astraIntrinsics());
}

RobotTrials::~RobotTrials() = default;

ArmFeasibility RobotTrials::Impl::evaluate(Arm arm, const Pose& grasp_tcp,
                                           const RobotTrialScenario& sc,
                                           plan::CollisionChecker& checker,
                                           const plan::JointVector& home, std::uint64_t seed,
                                           Motion* motion) const {
  const auto start = Clock::now();
  const plan::KinematicChain& chain = chains.at(arm);
  const ArmGraspSettings& gs = sc.grasp.at(arm);
  ArmFeasibility f;
  f.why_not = "no_ik: the pre-grasp pose is out of reach or in collision";
  std::vector<std::string> effector_links;
  for (const std::string& link : checker.linkNames())
    if (isEffectorLink(arm, link)) effector_links.push_back(link);
  // The pre-grasp distance ROBOT.md gives, then its minimum: a steep approach from high up puts
  // the full distance out of the arm's reach.
  for (double distance : {gs.pregrasp, gs.min_pregrasp}) {
    for (int side = 0; side < 2 && !f.feasible; ++side) {
      const Pose tcp = effectorPose(arm, side == 0 ? grasp_tcp : flipped(grasp_tcp), gs.palm_shift);
      const Eigen::Vector3d approach = tcp.rotation() * approachAxis(arm);
      const Pose pre = shifted(tcp, -distance * approach);
      const Pose lifted = shifted(tcp, Eigen::Vector3d(0, 0, sc.lift));
      // IK restarts go on until a pre-grasp has a free straight approach and a lift: a solution
      // that fails either is no use to the planner.
      struct Accepted {
        plan::JointVector q;
        std::vector<plan::JointVector> approach, lift;
      };
      std::vector<Accepted> accepted;
      std::string rejection;  // why the last converged pre-grasp was turned down
      plan::IkOptions ik;
      ik.seed = seed + std::uint64_t(side);
      // Reaching a pre-grasp near the head and torso takes many starts: most solutions there
      // put a link into the body.
      ik.restarts = 150;
      ik.accept = [&](const plan::JointVector& q) {
        plan::Collision hit;
        if (!checker.isFree(chain, q, &hit)) {
          rejection = fmt::format("pregrasp_in_collision: {} touches {}", hit.a, hit.b);
          return false;
        }
        auto approach_path = straightPath(chain, q, pre, tcp);
        if (!approach_path) {
          rejection = "approach_unreachable: no straight approach from the pre-grasp";
          return false;
        }
        // The end effector may touch the object and come close to the table on the last
        // stretch (the placement keeps its fingers above the table top).
        for (const std::string& link : effector_links) {
          checker.allowContact(link, "object");
          checker.allowContact(link, "table");
        }
        bool free = true;
        for (std::size_t i = 1; i < approach_path->size() && free; ++i)
          free = plan::segmentIsFree(chain, checker, (*approach_path)[i - 1], (*approach_path)[i],
                                     sc.planning.resolution, &hit);
        for (const std::string& link : effector_links) {
          checker.allowContact(link, "object", false);
          checker.allowContact(link, "table", false);
        }
        if (!free) {
          rejection = fmt::format("approach_in_collision: {} touches {}", hit.a, hit.b);
          return false;
        }
        auto lift_path = straightPath(chain, approach_path->back(), tcp, lifted);
        if (!lift_path) {
          rejection = fmt::format("lift_unreachable: the arm cannot lift {:.2f} m", sc.lift);
          return false;
        }
        accepted.push_back({q, std::move(*approach_path), std::move(*lift_path)});
        return true;
      };
      const plan::IkResult pre_ik = plan::solveIk(chain, pre, home, ik);
      if (!pre_ik.reached()) {
        if (!rejection.empty())
          f.why_not = rejection;
        else if (f.why_not.rfind("no_ik", 0) == 0)
          f.why_not =
              fmt::format("no_ik: the pre-grasp is {:.0f} mm and {:.0f} deg out of reach",
                          1000 * pre_ik.best_position_error, pre_ik.best_angle_error * 180 / kPi);
        continue;
      }
      for (std::size_t k = 0; k < accepted.size() && k < 4 && !f.feasible; ++k) {
        plan::PlanOptions po = sc.planning;
        po.seed = seed;
        const plan::PlanResult plan = plan::planMotion(chain, checker, home, accepted[k].q, po);
        if (!plan.solved()) {
          f.why_not = fmt::format("plan_failed: {} {}", plan::toString(plan.status), plan.detail);
          continue;
        }
        f.feasible = true;
        f.why_not.clear();
        if (motion) {
          motion->to_pregrasp = plan.path;
          motion->approach = accepted[k].approach;
          motion->lift = accepted[k].lift;
          motion->approach_length = distance;
        }
      }
    }
    if (f.feasible) break;
  }
  f.plan_seconds = secondsSince(start);
  return f;
}

namespace {

// Follows `t` with the joint servos, then waits up to `settle` s for them to arrive.
void follow(sim::World& world, sim::JointPositionController& servos,
            const plan::KinematicChain& chain, const plan::Trajectory& t, double settle) {
  const double dt = world.settings().time_step;
  auto command = [&](const plan::JointVector& q) {
    for (int k = 0; k < chain.dof(); ++k)
      servos.setTarget(chain.joints()[std::size_t(k)].name, q[k]);
  };
  const long steps = long(std::ceil(t.duration() / dt));
  for (long i = 1; i <= steps; ++i) {
    command(t.at(double(i) * dt));
    world.step();
  }
  command(t.points.back());
  for (double waited = 0; waited < settle && servos.maxError() > 1e-3; waited += dt) world.step();
}

}  // namespace

void RobotTrials::Impl::execute(const RobotTrialScenario& sc, sim::World& world, sim::Body& robot,
                                sim::Body& object, const Motion& m, const BinCandidate& c,
                                RobotTrialRecord& record) const {
  const Arm arm = sc.arm;
  const plan::KinematicChain& chain = chains.at(arm);
  sim::JointPositionController servos(world, robot, robotServoedJoints());
  std::optional<sim::ParallelGripperController> gripper;
  const double per_finger = std::clamp(c.opening / 2, 0.0, kStroke);
  if (arm == Arm::kLeft) gripper.emplace(world, robot, kLeftFinger, kRightFinger);
  // Under the left arm's trials the hand stays open: its springs hold its fingers open.
  sim::UnderactuatedHandController hand(world, robot,
                                        sim::UnderactuatedHandController::hey5Actuators(), sc.hand);
  // The gripper travels closed (as the planner saw it) and opens at the pre-grasp.
  follow(world, servos, chain, plan::timePath(chain, m.to_pregrasp, sc.speed_fraction), 1.0);
  if (gripper) {
    gripper->open(per_finger);
    world.stepFor(per_finger / 0.05 + 0.1);  // the fingers' 0.05 m/s
  }
  follow(world, servos, chain, evenlyTimed(m.approach, m.approach_length / sc.approach_speed), 0.5);
  const Eigen::Vector3d before_close = object.linkPose(-1).translation();
  if (gripper) gripper->close();
  if (arm == Arm::kRight) hand.close();
  world.stepFor(sc.close_time);
  bool touching = false;
  for (const sim::ContactPoint& p : world.contacts("object", "robot"))
    touching = touching || isEffectorLink(arm, p.link_a) || isEffectorLink(arm, p.link_b);
  const double pushed = (object.linkPose(-1).translation() - before_close).norm();
  // An object under the table top has been pushed off it (by the approach or the closing) and
  // lies on the floor: a physical failure, told apart from the solver throwing it.
  const double below_table = sc.table_height - object.lowestZ();
  if (below_table > 0.05) {
    const Eigen::Vector3d now = object.linkPose(-1).translation();
    record.reason = "knocked_off";
    record.detail = fmt::format(
        "the arm pushed the object off the table: it lies at ({:.2f}, {:.2f}, {:.2f}) m, "
        "{:.2f} m from where it stood",
        now.x(), now.y(), now.z(), (now - record.object_position).norm());
    return;
  }
  // Closing fingers move an object by centimetres; half a metre is the solver throwing it.
  if (!(pushed < 0.5)) {
    record.reason = "sim_error";
    record.detail = fmt::format("the object flew {:.2f} m while the fingers closed", pushed);
    return;
  }
  if (!touching) {
    record.reason = "missed";
    record.detail =
        fmt::format("no finger touches the object after closing; it moved {:.1f} mm while closing",
                    1000 * pushed);
    return;
  }
  follow(world, servos, chain, evenlyTimed(m.lift, sc.lift / sc.lift_speed), 1.0);
  HoldJudge judge(sc.judge, sc.table_height, "object", "robot");
  const std::string tip = tipOf(arm);
  record.hold = watchHold(
      judge, world, object, [&] { return robot.linkPose(tip); },
      [&] { return gripper ? gripper->gripForce() : 0.0; });
  record.success = record.hold.held;
  const std::string& r = record.hold.reason;
  record.reason = r == "held" ? "held" : r == "dropped" ? "dropped" : "slipped";
  record.detail = record.hold.detail;
}

void RobotTrials::Impl::draw(const sim::World& world, const RobotTrialRecord& record,
                             TrialImages& images) {
  if (!images.head_depth.empty()) {
    // The middle of the head view (where the network looks), doubled, each bin's grasp in its
    // own colour and the executed one thickest.
    cv::Mat bgr = grasp::depthToBgr(images.head_depth);
    const cv::Scalar colours[] = {{60, 60, 255}, {60, 220, 60}, {255, 140, 40}, {0, 200, 255}};
    for (const BinCandidate& c : record.candidates) {
      const cv::Scalar colour = colours[std::max(0, c.bin) % 4];
      grasp::drawGrasp(bgr, c.rect, colour);
      if (c.bin == record.executed_bin)
        cv::circle(bgr, {int(c.rect.center.col), int(c.rect.center.row)}, 6, colour, 2);
    }
    const int side = std::min({240, bgr.cols, bgr.rows});
    const cv::Rect middle((bgr.cols - side) / 2, (bgr.rows - side) / 2, side, side);
    cv::resize(bgr(middle), images.grasps, {2 * side, 2 * side}, 0, 0, cv::INTER_NEAREST);
  }
  // The scene from the front left, above the table.
  if (!side) {
    side = std::make_unique<render::DepthCamera>(
        render::CameraIntrinsics::fromFieldOfView(480, 360, 50 * kPi / 180, 0.1, 6.0));
  }
  const Eigen::Vector3d target(0.45, 0.0, 0.9);
  const render::Frame f =
      side->capture(world, render::lookAt(target + Eigen::Vector3d(1.1, 0.9, 0.5), target));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::cvtColor(rgb, images.final_frame, cv::COLOR_RGB2BGR);
}

RobotTrialRecord RobotTrials::run(const RobotTrialScenario& sc, std::uint64_t seed, int trial,
                                  TrialImages* images) {
  Impl& im = *impl_;
  const auto wall_start = Clock::now();
  RobotTrialRecord record;
  record.scenario = sc.name;
  record.object = sc.object_id;
  record.arm = sc.arm;
  record.seed = seed;
  record.trial = trial;
  // The trial's random stream comes from its object, arm and number (FNV-1a of the names), so
  // adding objects or trials leaves the others' draws as they were.
  std::uint64_t stream = 1469598103934665603ull;
  for (char ch : sc.object_id + "/" + toString(sc.arm))
    stream = (stream ^ std::uint8_t(ch)) * 1099511628211ull;
  Rng rng = streamRng(seed, stream * 4096 + std::uint64_t(trial));
  const Eigen::Vector2d xy =
      sc.object_position + Eigen::Vector2d(uniform(rng, -sc.position_noise, sc.position_noise),
                                           uniform(rng, -sc.position_noise, sc.position_noise));
  record.object_yaw = sc.random_yaw ? uniform(rng, -kPi, kPi) : sc.object_yaw;
  const std::uint64_t plan_seed = rng();
  const sim::UrdfFile& object_urdf = im.object(sc.object_id);

  sim::World world(sc.physics);
  try {
    sim::Body& robot = addRobotAtTable(world, im.robot_urdf, sc.table_height);
    setRobotHome(robot);
    Pose object_pose = poseAt(xy.x(), xy.y(), sc.table_height + 0.001);
    object_pose.rotate(Eigen::AngleAxisd(record.object_yaw, Eigen::Vector3d::UnitZ()));
    sim::Body& object = world.addBody(object_urdf, object_pose, false, "object");
    if (sc.object_friction >= 0) object.setLateralFriction(-1, sc.object_friction);
    const double torso = robot.jointPosition("torso_lift_joint");
    const auto [pan, tilt] = headAt(im.robot_urdf, torso, object.worldBounds().center());
    robot.resetJoint("head_1_joint", pan);
    robot.resetJoint("head_2_joint", tilt);
    {
      // Everything holds still while the object settles.
      sim::JointPositionController servos(world, robot, robotServoedJoints());
      sim::ParallelGripperController gripper(world, robot, kLeftFinger, kRightFinger);
      world.stepFor(sc.settle_time);
    }
    record.object_position = object.linkPose(-1).translation();
    record.settle_seconds = secondsSince(wall_start);

    // The head camera's view and the proposer's grasps.
    auto t = Clock::now();
    const render::Camera camera(im.head->intrinsics(), robot.linkPose(kCameraLink));
    const render::Frame frame = im.head->capture(world, camera.worldFromOptical());
    const cv::Mat depth =
        cv::Mat(frame.height, frame.width, CV_32F, const_cast<float*>(frame.depth.data())).clone();
    if (images) images->head_depth = depth;
    record.render_seconds = secondsSince(t);
    t = Clock::now();
    std::vector<grasp::DecodedGrasp> proposals = im.propose(depth);
    record.propose_seconds = secondsSince(t);
    std::stable_sort(proposals.begin(), proposals.end(),
                     [](const auto& a, const auto& b) { return a.score > b.score; });

    // Each grasp in 3-D, and what each arm can make of it.
    t = Clock::now();
    plan::CollisionChecker checker(world, "robot", sc.collision);
    std::map<Arm, plan::JointVector> home;
    for (Arm arm : {Arm::kLeft, Arm::kRight}) {
      const plan::KinematicChain& chain = im.chains.at(arm);
      plan::JointVector q(chain.dof());
      for (int k = 0; k < chain.dof(); ++k)
        q[k] = robot.jointPosition(chain.joints()[std::size_t(k)].name);
      home[arm] = q;
    }
    std::optional<Motion> chosen;
    for (const grasp::DecodedGrasp& g : proposals) {
      BinCandidate c;
      c.bin = g.bin;
      c.rect = g.rect;
      c.score = g.score;
      // The executing arm's placement is the candidate's record; the other arm's feasibility is
      // judged on its own placement.
      for (Arm arm : {sc.arm, sc.arm == Arm::kLeft ? Arm::kRight : Arm::kLeft}) {
        const ArmGraspSettings& gs = sc.grasp.at(arm);
        GraspCandidate placed;
        GraspPlacement aim = gs.aim;
        aim.floor_z = sc.table_height;
        if (!graspFromRect(g.rect, depth, camera, gs.placement, placed, aim)) {
          c.arms[arm].why_not =
              aim.approach == ApproachAxis::kSide
                  ? "not_placed: no depth at its centre, or the side wrap's line meets no front"
                  : "not_placed: no depth at its centre, or the fingers cannot reach down the "
                    "object";
          continue;
        }
        if (arm == sc.arm) {
          c.placed = true;
          c.tcp = placed.tcp;
          c.opening = placed.opening;
        }
        Motion m;
        const bool wanted = arm == sc.arm && !chosen;
        c.arms[arm] =
            im.evaluate(arm, placed.tcp, sc, checker, home[arm], plan_seed, wanted ? &m : nullptr);
        if (wanted && c.arms[arm].feasible) {
          chosen = m;
          record.executed_bin = c.bin;
        }
      }
      record.candidates.push_back(c);
    }
    record.plan_seconds = secondsSince(t);

    t = Clock::now();
    if (!chosen) {
      bool any_plan_failure = false;
      for (const BinCandidate& c : record.candidates)
        if (c.arms.count(sc.arm) && c.arms.at(sc.arm).why_not.rfind("plan_failed", 0) == 0)
          any_plan_failure = true;
      record.reason = any_plan_failure ? "plan_failed" : "no_feasible_grasp";
      record.detail = record.candidates.empty()
                          ? "the proposer gave no grasp"
                          : fmt::format("none of the {} grasps is feasible for the {} arm",
                                        record.candidates.size(), toString(sc.arm));
    } else {
      const BinCandidate* executed = nullptr;
      for (const BinCandidate& c : record.candidates)
        if (c.bin == record.executed_bin) executed = &c;
      im.execute(sc, world, robot, object, *chosen, *executed, record);
    }
    record.execute_seconds = secondsSince(t);
  } catch (const sim::SimulationError& e) {
    record.success = false;
    record.reason = "sim_error";
    record.detail = e.what();
  }
  record.sim_seconds = world.time();
  if (images) im.draw(world, record, *images);
  record.wall_seconds = secondsSince(wall_start);
  return record;
}

}  // namespace orangesim::experiment
