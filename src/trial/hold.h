// trial: the scripted hold — one object on a table, a free-floating end effector (parallel
// gripper or underactuated hand on a motor-driven 6-DoF mount) brought to a given grasp pose,
// closed, lifted and judged for the hold time. Every force goes through joints and contacts.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"
#include "scene/effector.h"
#include "scene/morphology.h"
#include "sim/hand_controller.h"
#include "sim/scene.h"
#include "sim/world_settings.h"
#include "trial/judge.h"

namespace orangesim::trial {

struct HoldScenario {
  std::string name;
  std::string object_urdf;  // path to the object's URDF
  Pose object_pose =
      Pose::Identity();  // object's root link frame, world (z up; table top at table_height)
  scene::Effector effector = scene::Effector::kGripper;
  // The end effector's grasp frame (TCP) at the grasp, world. Gripper: x = approach direction,
  // y = closing direction. Hand: y = approach (out of the palm), x = along the fingers.
  Pose grasp = Pose::Identity();
  double table_height = 0.72;                  // m, top surface
  Eigen::Vector2d table_center{0.8, 0.0};      // m, world x and y of the top's centre
  Eigen::Vector3d table_size{1.2, 0.8, 0.04};  // m
  double table_friction = 1.0;
  double object_friction = -1;            // lateral, overrides the URDF's when >= 0
  sim::BodyProperties object_properties;  // rolling and spinning friction, mass
  double object_scale = 1;                // of the object's size, same density (a variant)
  scene::Morphology morphology;           // of the effector (a variant of its URDF)
  // The variants' URDFs when the scale or the morphology change the models (useVariants):
  // a hold with either and no variant is refused.
  std::string object_variant, effector_variant;
  // The grasping links' lateral friction (pads; palm and phalanges), overriding the URDF's and
  // `contacts` when >= 0. Bullet multiplies it with the object's.
  double effector_friction = -1;
  double gripper_force = -1;  // N per finger motor, over the URDF's effort when > 0
  // Per-link <contact> overrides of the object's and the end effector's URDFs, applied after
  // object_friction: body ("object" or "effector") -> link name -> coefficients.
  std::map<std::string, std::map<std::string, sim::LinkContact>> contacts;
  double pregrasp = 0.15;         // m back along the approach axis
  double approach_speed = 0.08;   // m/s
  double gripper_opening = 0.04;  // m per finger before closing
  double close_time = 1.5;        // s allowed for closing
  double lift = 0.2;              // m
  double lift_speed = 0.1;        // m/s
  sim::WorldSettings physics;
  sim::HandSettings hand;
  JudgeSettings judge;
  bool trace = false;  // log each phase: object displacement and which links touch it
};

// The scene of a hold at its start: the table, the object, and the end effector on its mount at
// the pre-grasp pose with the gripper open. The camera and the planner can build the same one.
sim::SceneDescription holdScene(const HoldScenario& scenario, const std::string& project_root);

// The scenario's grasp and its six neighbours `distance` metres away along world x, y and z:
// how robust a hold is to small errors in the grasp pose.
std::vector<Pose> perturbedGrasps(const Pose& grasp, double distance);

// Runs one hold; never throws for physics: a blow-up is a record with reason "sim error".
// `project_root` locates robots/ for the end-effector URDFs.
HoldRecord runHold(const HoldScenario& scenario, const std::string& project_root);

}  // namespace orangesim::trial
