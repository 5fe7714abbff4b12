// trial: per-arm feasibility of a grasp. An arm can execute a grasp when some pre-grasp pose
// behind it (at the arm's pre-grasp distance, else its minimum; the grasp as given or turned
// half a turn about its approach) has a collision-free IK solution from which a straight
// approach to the grasp and a straight lift are free and reachable, and OMPL finds a path of
// torso and arm from the home posture to it. The motion found is what execution follows.
#pragma once

#include <cstdint>
#include <string>

#include "core/pose.h"
#include "plan/collision.h"
#include "plan/planner.h"
#include "scene/robot_model.h"
#include "trial/arm_grasp.h"
#include "trial/arm_motion.h"

namespace orangesim::trial {

// Why a grasp cannot be executed by one arm ("" when it can).
struct ArmFeasibility {
  bool feasible = false;
  std::string why_not;      // "no_ik ...", "approach_in_collision ...", "plan_failed ...", ...
  double plan_seconds = 0;  // wall time of IK and planning for this candidate
};

// What feasibility needs of a trial beyond the arm's grasp settings.
struct ReachSettings {
  double lift = 0.2;           // m straight up after closing
  plan::PlanOptions planning;  // its seed is replaced by the caller's
};

// Judges grasp `grasp_tcp` (world, the gripper's convention) for the arm carrying `arm`, from
// the joint positions `home` of its chain, in the world `checker` holds. Deterministic for a
// given `seed`. `motion`, when given, receives the motion of the first feasible pre-grasp.
ArmFeasibility checkFeasibility(const scene::RobotModel& robot, scene::Effector arm,
                                const Pose& grasp_tcp, const ArmGraspSettings& grasp,
                                const ReachSettings& reach, plan::CollisionChecker& checker,
                                const plan::JointVector& home, std::uint64_t seed,
                                ArmMotion* motion);

}  // namespace orangesim::trial
