#include "sim/joint_controller.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <algorithm>
#include <cmath>

#include "sim/detail_joint_rows.h"

namespace orangesim::sim {

JointPositionController::JointPositionController(World& world, Body& body,
                                                 const std::vector<std::string>& joints,
                                                 double gain)
    : body_(body), world_(world), gain_(gain) {
  for (const std::string& name : joints) {
    const Joint& j = body.joint(name);
    if (!j.moves())
      throw Error("joint '" + name + "' of '" + body.name() +
                  "' is fixed and cannot be controlled");
    auto* motor = new internal::JointVelocityMotor(body.multibody(), j.link,
                                                   world.settings().response_reuse_tolerance);
    world.bullet().addMultiBodyConstraint(motor);
    body.setServoed(j, true);
    channels_.push_back({&j, motor, body.jointPosition(name)});
  }
  pre_step_ = world.addPreStep([this](double dt) { update(dt); });
}

JointPositionController::~JointPositionController() {
  world_.removePreStep(pre_step_);
  for (auto& c : channels_) {
    world_.bullet().removeMultiBodyConstraint(c.motor);
    delete c.motor;
    body_.setServoed(*c.joint, false);
  }
}

const JointPositionController::Channel& JointPositionController::channel(
    const std::string& joint) const {
  for (const auto& c : channels_) {
    if (c.joint->name == joint) return c;
  }
  throw Error("joint '" + joint + "' is not controlled by this controller");
}

void JointPositionController::setTarget(const std::string& joint, double position) {
  auto& c = const_cast<Channel&>(channel(joint));
  c.target = std::clamp(position, c.joint->lower, c.joint->upper);
}

double JointPositionController::target(const std::string& joint) const {
  return channel(joint).target;
}

double JointPositionController::maxError() const {
  double e = 0;
  for (const auto& c : channels_)
    e = std::max(e, std::abs(c.target - body_.multibody()->getJointPos(c.joint->link)));
  return e;
}

void JointPositionController::update(double dt) {
  for (auto& c : channels_) {
    const double q = body_.multibody()->getJointPos(c.joint->link);
    const double v = std::clamp(gain_ * (c.target - q), -c.joint->velocity, c.joint->velocity);
    c.motor->setTarget(v, c.joint->effort * dt);
  }
}

}  // namespace orangesim::sim
