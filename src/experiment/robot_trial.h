// experiment: the paper's robot trial. The robot stands at the table with one object on it, turns
// its head camera to the object and renders it, a grasp proposer (ORANGE) gives the best grasp of
// each orientation bin, each grasp becomes a 3-D pose for each arm's end effector (the gripper on
// the left arm, the hand's power grasp on the right), and the arm under test keeps the ones it can
// reach without collision (IK + OMPL plan of torso and arm to the pre-grasp, a straight approach).
// The best feasible one is executed with the joint controllers: plan, approach, close, lift, and
// the 10-second hold judge. Every force goes through joints and contacts.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/pose.h"
#include "experiment/grasp_candidates.h"
#include "experiment/judge.h"
#include "grasp/decode.h"
#include "plan/collision.h"
#include "plan/planner.h"
#include "sim/hand_controller.h"
#include "sim/world_settings.h"

namespace orangesim::experiment {

// The left arm carries the parallel gripper, the right arm the underactuated hand.
enum class Arm { kLeft, kRight };
const char* toString(Arm arm);          // "left" or "right"
Arm parseArm(const std::string& name);  // "left"/"gripper" or "right"/"hand"; else Error
const char* effectorOf(Arm arm);        // "gripper" or "hand"

// How one arm turns an image grasp into a motion.
struct ArmGraspSettings {
  double pregrasp = 0.20;      // m back along the approach (ROBOT.md: gripper 0.20, hand 0.10)
  double min_pregrasp = 0.12;  // m, tried when the first is out of reach (ROBOT.md's minimum)
  // How the TCP is placed from the depth (grasp_candidates.h): how far beyond the surface, how
  // far the fingers reach beyond the TCP, the widest opening.
  CandidateOptions placement;
  // What the approach follows, the opening margin and the side wrap's heights; floor_z is the
  // table's, set per trial. Defaults: along the ray, 1.5 cm margin, the side wrap 6 cm up.
  GraspPlacement aim{0, ApproachAxis::kRay, 0.015, 0.06};
  // m the hand's grasp frame moves along its closing axis (towards the fingers) so that the
  // object sits deeper in the hand, towards the thumb: with the object centred on the frame the
  // fingertips alone reached it, 1.5 cm deeper the hand on the arm held the chips can.
  double palm_shift = 0;
};
ArmGraspSettings defaultGraspSettings(Arm arm);

struct RobotTrialScenario {
  std::string name = "robot_trial";
  std::string object_id = "001_chips_can";    // a folder of objects/
  Arm arm = Arm::kLeft;                       // the arm that executes
  Eigen::Vector2d object_position{0.6, 0.0};  // m on the table (world x, y), before the noise
  double position_noise = 0.03;  // m: uniform within +- this along world x and y (seeded)
  bool random_yaw = true;        // uniform over a full turn (seeded), else object_yaw
  double object_yaw = 0;         // rad
  double table_height = 0.72;    // m, top surface
  double object_friction = -1;   // lateral, overrides the URDF's when >= 0
  double settle_time = 0.5;      // s before the camera looks
  std::map<Arm, ArmGraspSettings> grasp{{Arm::kLeft, defaultGraspSettings(Arm::kLeft)},
                                        {Arm::kRight, defaultGraspSettings(Arm::kRight)}};
  double approach_speed = 0.05;  // m/s for the straight approach (ROBOT.md: at most 0.08)
  double close_time = 1.5;       // s
  double lift = 0.2;             // m, straight up
  double lift_speed = 0.05;      // m/s
  double speed_fraction = 0.5;   // of the joints' velocity limits along planned paths
  plan::PlanOptions planning;    // its seed is replaced by the trial's
  plan::CollisionOptions collision;
  sim::WorldSettings physics;
  sim::HandSettings hand;
  JudgeSettings judge;
};

// Why a grasp cannot be executed by one arm ("" when it can).
struct ArmFeasibility {
  bool feasible = false;
  std::string why_not;      // "no_ik ...", "approach_in_collision ...", "plan_failed ...", ...
  double plan_seconds = 0;  // wall time of IK and planning for this candidate
};

// One bin's best grasp: in the image, in the world, and what each arm made of it.
struct BinCandidate {
  int bin = -1;
  grasp::GraspRect rect;  // head camera pixels
  double score = 0;
  // As the executing arm places it (each arm places it its own way, ArmGraspSettings):
  bool placed = false;          // false: no depth at its centre, or no room for the fingers
  Pose tcp = Pose::Identity();  // gripper convention: x approach, y closing (world)
  double opening = 0;           // m
  std::map<Arm, ArmFeasibility> arms;
};

struct RobotTrialRecord {
  std::string scenario, object;
  Arm arm = Arm::kLeft;
  std::uint64_t seed = 0;
  int trial = 0;
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();  // m, settled, world
  double object_yaw = 0;                                      // rad, as placed
  std::vector<BinCandidate> candidates;
  int executed_bin = -1;
  bool success = false;
  // "held", "no_feasible_grasp", "plan_failed", "missed", "knocked_off" (pushed off the table
  // before the lift), "slipped", "dropped", "sim_error"
  std::string reason, detail;
  HoldRecord hold;  // the judge's record when the hold was judged
  // Wall time per phase (s) and in all; simulated time (s).
  double settle_seconds = 0, render_seconds = 0, propose_seconds = 0, plan_seconds = 0,
         execute_seconds = 0, wall_seconds = 0, sim_seconds = 0;
};

// Grasps for a head depth image (metres, CV_32F; 0 where nothing): one per orientation bin, in
// camera pixels, with their scores and bins.
using BinGraspProposer = std::function<std::vector<grasp::DecodedGrasp>(const cv::Mat& depth)>;

struct TrialImages {
  cv::Mat head_depth;   // CV_32F metres
  cv::Mat grasps;       // BGR: the head depth with each bin's grasp drawn (the executed thick)
  cv::Mat final_frame;  // BGR: the scene from the side when the trial ended
};

class RobotTrials {
 public:
  // Loads the robot once and makes the head camera's EGL context (throws Error for a machine
  // without EGL or a bad robot URDF).
  RobotTrials(const std::string& project_root, BinGraspProposer propose);
  ~RobotTrials();

  // Runs trial `trial` of `scenario` from `seed` (the object's noise and the planner's samples
  // come from a random stream of the seed, the object, the arm and the trial number). Physics
  // blow-ups and unreachable grasps are records, never exceptions; throws Error for an unknown
  // object. `images`, when given, receives the pictures.
  RobotTrialRecord run(const RobotTrialScenario& scenario, std::uint64_t seed, int trial,
                       TrialImages* images = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The pan and tilt (rad) that point the head camera's optical axis at `target` (world) with the
// torso at `torso` (m), within the joints' limits (clamped there when the target lies beyond).
std::pair<double, double> headAt(const sim::UrdfFile& robot, double torso,
                                 const Eigen::Vector3d& target);

}  // namespace orangesim::experiment
