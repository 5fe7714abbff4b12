// sim: the parallel gripper's drive — two prismatic fingers, each with a force-limited motor (the
// URDF's effort is the grasp force), coupled by a gear constraint so they stay centred.
#pragma once

#include <string>

#include "sim/world.h"

class btMultiBodyGearConstraint;

namespace orangesim::sim {
namespace internal {
class JointVelocityMotor;
}

class ParallelGripperController {
 public:
  // Finger joints open with positive values (0 = closed). Holds the current opening at first.
  ParallelGripperController(World& world, Body& body, const std::string& left_joint,
                            const std::string& right_joint);
  ~ParallelGripperController();
  ParallelGripperController(const ParallelGripperController&) = delete;
  ParallelGripperController& operator=(const ParallelGripperController&) = delete;

  // Each finger's motor pushes with at most `newtons` instead of its joint's URDF effort (a
  // scenario's gripper_force); <= 0 goes back to the URDF's.
  void setForceLimit(double newtons) { force_limit_ = newtons; }
  // Moves both fingers to `per_finger` metres from the centre (position control).
  void open(double per_finger);
  // Closes at the joints' velocity limit; once the fingers meet resistance each pushes with at
  // most its effort limit (N): the grip force.
  void close();

  double fingerPosition() const;  // mean of the two joints, m
  double asymmetry() const;       // |left - right|, m
  // Mean closing force the two finger motors applied in the last step (N; positive squeezes).
  double gripForce() const;

 private:
  void update(double dt);

  World& world_;
  Body& body_;
  const Joint* left_;
  const Joint* right_;
  internal::JointVelocityMotor* motors_[2];
  btMultiBodyGearConstraint* gear_;
  bool closing_ = false;
  double target_ = 0;
  double force_limit_ = -1;  // N per finger; <= 0: the URDF's effort
  double last_dt_ = 0;
  int pre_step_ = -1;
};

}  // namespace orangesim::sim
