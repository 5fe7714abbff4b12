// scene: the two end effectors and the facts about them that every caller shares: names, the
// tool frame, the approach axis in it, the gripper's finger joints and stroke, and which links
// count as the effector touching an object. The robot carries the parallel gripper on its left
// arm and the underactuated hand on its right, so an Effector also names an arm.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/urdf_loader.h"

namespace orangesim::scene {

enum class Effector { kGripper, kHand };

const char* toString(Effector e);  // "gripper" or "hand"
const char* armName(Effector e);   // "left" or "right": the robot's arm that carries it
// "gripper" or "hand"; throws Error otherwise.
Effector parseEffector(const std::string& name);
// "left" or "gripper", "right" or "hand"; throws Error otherwise.
Effector parseArm(const std::string& name);

// The gripper's finger joints (the free gripper's and the robot's left arm's) and their stroke.
inline constexpr const char* kLeftFingerJoint = "gripper_left_finger_joint";
inline constexpr const char* kRightFingerJoint = "gripper_right_finger_joint";
inline constexpr double kGripperStroke = 0.045;  // m per finger (the URDF's joint limit)

// The tool frame (TCP) link: gripper_grasping_frame or hand_grasping_frame.
const char* tcpLink(Effector e);
// The approach direction in the TCP frame: the gripper's x, the hand's y (out of the palm). The
// gripper closes along its y, the hand squeezes along its x (fingers against the thumb).
Eigen::Vector3d approachAxis(Effector e);

// Whether `link` is part of the effector that grasps: the gripper's fingers; the hand's palm,
// thumb and fingers (a power grasp closes with the palm on the object).
bool isEffectorLink(Effector e, const std::string& link);

// Sets the lateral friction of every link of `links` that isEffectorLink(e, ...) says grasps, in
// `contacts` (a SceneBody's per-link overrides), other coefficients kept: the pads' or the
// phalanges' friction as a scenario sets it.
void setEffectorFriction(Effector e, const std::vector<std::string>& links, double lateral,
                         std::map<std::string, sim::LinkContact>& contacts);

}  // namespace orangesim::scene
