#include "scene/effector.h"

#include "core/error.h"

namespace orangesim::scene {

const char* toString(Effector e) { return e == Effector::kGripper ? "gripper" : "hand"; }
const char* armName(Effector e) { return e == Effector::kGripper ? "left" : "right"; }

Effector parseEffector(const std::string& name) {
  if (name == "gripper") return Effector::kGripper;
  if (name == "hand") return Effector::kHand;
  throw Error("unknown end effector '" + name + "' (use gripper or hand)");
}

Effector parseArm(const std::string& name) {
  if (name == "left" || name == "gripper") return Effector::kGripper;
  if (name == "right" || name == "hand") return Effector::kHand;
  throw Error("unknown arm '" + name + "' (use left or gripper, right or hand)");
}

const char* tcpLink(Effector e) {
  return e == Effector::kGripper ? "gripper_grasping_frame" : "hand_grasping_frame";
}

Eigen::Vector3d approachAxis(Effector e) {
  return e == Effector::kGripper ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
}

bool isEffectorLink(Effector e, const std::string& link) {
  return e == Effector::kGripper
             ? link.rfind("gripper_", 0) == 0 && link.find("finger") != std::string::npos
             : link.rfind("hand_", 0) == 0;
}

void setEffectorFriction(Effector e, const std::vector<std::string>& links, double lateral,
                         std::map<std::string, sim::LinkContact>& contacts) {
  for (const std::string& link : links)
    if (isEffectorLink(e, link)) contacts[link].lateral = lateral;
}

}  // namespace orangesim::scene
