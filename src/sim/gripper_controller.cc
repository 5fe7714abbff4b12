#include "sim/gripper_controller.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <algorithm>
#include <cmath>

#include "sim/detail_joint_rows.h"

namespace orangesim::sim {
namespace {
constexpr double kPositionGain = 20.0;  // 1/s, when opening to a position
}

ParallelGripperController::ParallelGripperController(World& world, Body& body,
                                                     const std::string& left_joint,
                                                     const std::string& right_joint)
    : world_(world), body_(body), left_(&body.joint(left_joint)), right_(&body.joint(right_joint)) {
  btMultiBody* mb = body.multibody();
  const Joint* joints[2] = {left_, right_};
  for (int k = 0; k < 2; ++k) {
    if (joints[k]->type != JointType::kPrismatic)
      throw Error("gripper finger joint '" + joints[k]->name + "' is not prismatic");
    motors_[k] = new internal::JointVelocityMotor(mb, joints[k]->link,
                                                  world.settings().response_reuse_tolerance);
    world.bullet().addMultiBodyConstraint(motors_[k]);
    body.setServoed(*joints[k], true);
  }
  // Gear ratio -1 with both joints opening positively keeps q_left = q_right; erp 1, or the gear
  // only acts on velocities and the fingers drift apart (PHYSICS.md).
  gear_ = new btMultiBodyGearConstraint(mb, left_->link, mb, right_->link, btVector3(0, 0, 0),
                                        btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                        btMatrix3x3::getIdentity());
  gear_->setGearRatio(-1);
  gear_->setErp(1);
  world.bullet().addMultiBodyConstraint(gear_);
  target_ = fingerPosition();
  pre_step_ = world.addPreStep([this](double dt) { update(dt); });
}

ParallelGripperController::~ParallelGripperController() {
  world_.removePreStep(pre_step_);
  world_.bullet().removeMultiBodyConstraint(gear_);
  delete gear_;
  for (auto* m : motors_) {
    world_.bullet().removeMultiBodyConstraint(m);
    delete m;
  }
  body_.setServoed(*left_, false);
  body_.setServoed(*right_, false);
}

void ParallelGripperController::open(double per_finger) {
  closing_ = false;
  target_ = std::clamp(per_finger, left_->lower, left_->upper);
}

void ParallelGripperController::close() { closing_ = true; }

double ParallelGripperController::fingerPosition() const {
  const btMultiBody* mb = body_.multibody();
  return 0.5 * (mb->getJointPos(left_->link) + mb->getJointPos(right_->link));
}

double ParallelGripperController::asymmetry() const {
  const btMultiBody* mb = body_.multibody();
  return std::abs(mb->getJointPos(left_->link) - mb->getJointPos(right_->link));
}

double ParallelGripperController::gripForce() const {
  if (last_dt_ <= 0) return 0;
  return -0.5 * (motors_[0]->lastImpulse() + motors_[1]->lastImpulse()) / last_dt_;
}

void ParallelGripperController::update(double dt) {
  last_dt_ = dt;
  const btMultiBody* mb = body_.multibody();
  const Joint* joints[2] = {left_, right_};
  for (int k = 0; k < 2; ++k) {
    const double q = mb->getJointPos(joints[k]->link);
    const double v = closing_ ? -joints[k]->velocity
                              : std::clamp(kPositionGain * (target_ - q), -joints[k]->velocity,
                                           joints[k]->velocity);
    motors_[k]->setTarget(v, (force_limit_ > 0 ? force_limit_ : joints[k]->effort) * dt);
  }
}

}  // namespace orangesim::sim
