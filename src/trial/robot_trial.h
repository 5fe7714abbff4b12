// trial: the paper's robot trial, stage by stage. The robot stands at the table with one object
// on it (scene/), turns its head camera to the object and renders it; a grasp proposer gives the
// best grasps of each orientation bin (perception.h); each grasp is placed in the world for each
// arm (arm_grasp.h: the gripper on the left arm, the hand's power grasp on the right); each arm
// keeps the ones it can reach (feasibility.h: IK, an OMPL plan of torso and arm, a straight
// approach and lift); the arm under test executes its best feasible one (arm_motion.h, then
// execution.h: close, lift) and the 10-second hold judge (judge.h) watches. Every force goes
// through joints and contacts.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/pose.h"
#include "grasp/rectangle.h"
#include "plan/collision.h"
#include "plan/planner.h"
#include "render/depth_noise.h"
#include "scene/robot_model.h"
#include "sim/hand_controller.h"
#include "sim/scene.h"
#include "sim/world_settings.h"
#include "trial/arm_grasp.h"
#include "trial/feasibility.h"
#include "trial/judge.h"
#include "trial/perception.h"

namespace orangesim::trial {

// Every outcome a robot trial's record can name, in the order the summaries list them.
inline constexpr const char* kTrialOutcomes[] = {"held",    "no_feasible_grasp", "plan_failed",
                                                 "missed",  "knocked_off",       "slipped",
                                                 "dropped", "sim_error"};

struct RobotTrialScenario {
  std::string name = "robot_trial";
  std::string object_id = "001_chips_can";          // a folder of objects/
  scene::Effector arm = scene::Effector::kGripper;  // the arm that executes (by its effector)
  Eigen::Vector2d object_position{0.6, 0.0};        // m on the table (world x, y), before the noise
  double position_noise = 0.03;           // m: uniform within +- this along world x and y (seeded)
  bool random_yaw = true;                 // uniform over a full turn (seeded), else object_yaw
  double object_yaw = 0;                  // rad
  double table_height = 0.72;             // m, top surface
  double object_friction = -1;            // lateral, overrides the URDF's when >= 0
  sim::BodyProperties object_properties;  // rolling and spinning friction, mass
  double object_scale = 1;                // of the objects' size, same density (variants)
  // Object id -> its scaled variant's URDF (useObjectVariants); a scale without its object's
  // variant is refused. The robot's morphology is its model's (RobotTrials::useRobot).
  std::map<std::string, std::string> object_variants;
  // The executing effector's grasping links' lateral friction (the pads; the palm and the
  // phalanges), overriding the URDF's when >= 0. Bullet multiplies it with the object's.
  double effector_friction = -1;
  double gripper_force = -1;  // N per finger motor of the gripper, over the URDF's when > 0
  double settle_time = 0.5;   // s before the camera looks
  // The head camera's sensor errors (a structured-light sensor's, as the paper's robot had), drawn
  // anew for every trial; nullopt: the perfect rendered depth.
  std::optional<render::DepthNoise> camera_noise = render::DepthNoise{};
  std::map<scene::Effector, ArmGraspSettings> grasp{
      {scene::Effector::kGripper, defaultGraspSettings(scene::Effector::kGripper)},
      {scene::Effector::kHand, defaultGraspSettings(scene::Effector::kHand)}};
  double approach_speed = 0.05;  // m/s for the straight approach (ROBOT.md: at most 0.08)
  double close_time = 1.5;       // s
  double lift = 0.2;             // m, straight up
  double lift_speed = 0.05;      // m/s
  double speed_fraction = 0.5;   // of the joints' velocity limits along planned paths
  plan::PlanOptions planning;    // its seed is replaced by the trial's
  // Also judge each candidate's feasibility for the arm not under test (BinCandidate::arms then
  // holds both): a record of what the other arm could have done, which nothing in the trial
  // reads. Off, the trial checks only its own arm (IK and planning for the hand's side grasps cost
  // a third of the main job's planning time).
  bool other_arm = false;
  // Also judge the feasibility of the candidates ranked below the one chosen (BinCandidate::arms
  // is empty for them otherwise): a record of what else the arms could have done, which nothing
  // in the trial reads. Off, the checks stop at the first feasible grasp (the gripper's checks
  // of the rest were half of its trials' time).
  bool check_all = false;
  plan::CollisionOptions collision;
  // Log each phase of the execution (pre-grasp, approach, close, lift, the hold's end): where
  // the object is against the tool frame and what touches it, with forces (run --trace).
  bool trace = false;
  sim::WorldSettings physics;
  sim::HandSettings hand;
  JudgeSettings judge;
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
  std::map<scene::Effector, ArmFeasibility> arms;  // the arm under test's; both with other_arm
  // What the head camera's ray through the rectangle's centre meets first: "object", "table",
  // a robot link ("robot/<link>"), or "" for nothing. The world's truth, for the record and the
  // pictures' tally; nothing that chooses a grasp reads it.
  std::string sees;
};

struct RobotTrialRecord {
  std::string scenario, object;
  scene::Effector arm = scene::Effector::kGripper;
  std::uint64_t seed = 0;
  int trial = 0;
  Eigen::Vector3d object_position = Eigen::Vector3d::Zero();  // m, settled, world
  double object_yaw = 0;                                      // rad, as placed
  std::vector<BinCandidate> candidates;
  int executed_bin = -1;
  int executed_candidate = -1;  // its index in `candidates`; -1 when none was executed
  bool success = false;
  // One of kTrialOutcomes: "held", "no_feasible_grasp", "plan_failed", "missed", "knocked_off"
  // (pushed off the table before the lift), "slipped", "dropped", "sim_error"
  std::string reason, detail;
  HoldRecord hold;  // the judge's record when the hold was judged
  // Wall time per phase (s) and in all; simulated time (s).
  double settle_seconds = 0, render_seconds = 0, propose_seconds = 0, plan_seconds = 0,
         execute_seconds = 0, wall_seconds = 0, sim_seconds = 0;
};

struct TrialImages {
  cv::Mat head_depth;   // CV_32F metres
  cv::Mat grasps;       // BGR: the head depth with each bin's grasp drawn (the executed thick)
  cv::Mat final_frame;  // BGR: the scene from the side when the trial ended
  // With RobotTrialScenario::trace: a close-up of the object after each phase of the execution
  // (pregrasp, approach, close, lift), BGR, in that order.
  std::vector<std::pair<std::string, cv::Mat>> phases;
};

// Runs robot trials in one process: the robot model (shared, immutable), the proposer and the
// cameras (EGL contexts) are this object's; each trial builds its own World, collision checker
// and controllers. Not thread-safe: one per worker process.
class RobotTrials {
 public:
  // Makes the head camera's EGL context, and the side camera's with `pictures` (throws Error
  // for a machine without EGL).
  RobotTrials(std::shared_ptr<const scene::RobotModel> robot, const std::string& project_root,
              std::unique_ptr<GraspProposer> proposer, bool pictures = false);
  ~RobotTrials();
  RobotTrials(RobotTrials&&) noexcept;
  RobotTrials& operator=(RobotTrials&&) noexcept;

  // Runs trial `trial` of `scenario` from `seed` (the object's noise and the planner's samples
  // come from a random stream of the seed, the object, the arm and the trial number). Physics
  // blow-ups and unreachable grasps are records, never exceptions; throws Error for an unknown
  // object, or for `images` without `pictures`. `images`, when given, receives the pictures.
  RobotTrialRecord run(const RobotTrialScenario& scenario, std::uint64_t seed, int trial,
                       TrialImages* images = nullptr);
  // The robot the next trials run on (a morphology variant, say).
  void useRobot(std::shared_ptr<const scene::RobotModel> robot) { robot_ = std::move(robot); }

 private:
  struct Stages;
  void drawPictures(const RobotTrialRecord& record, const sim::World& world, TrialImages& images);
  // With trace: a close-up of the object after each phase, into images.phases.
  std::function<void(const std::string&)> phasePictures(const RobotTrialScenario& sc,
                                                        const sim::World& world,
                                                        const RobotTrialRecord& record,
                                                        TrialImages& images);
  std::shared_ptr<const scene::RobotModel> robot_;
  std::string root_;
  std::unique_ptr<GraspProposer> proposer_;
  std::unique_ptr<render::DepthCamera> head_, side_;
};

}  // namespace orangesim::trial
