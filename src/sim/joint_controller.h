// sim: joint position control within the URDF's effort and velocity limits, through Bullet joint
// velocity motors (a servo: v = clamp(gain * error, +-velocity limit), impulse <= effort * dt).
// The servo damps its joints, so their URDF damping rows are left out while it runs.
#pragma once

#include <string>
#include <vector>

#include "sim/world.h"

namespace orangesim::sim {
namespace internal {
class JointVelocityMotor;
}

class JointPositionController {
 public:
  // Controls `joints` of `body` (by name), holding their current positions until told otherwise.
  // gain: 1/s from position error to velocity target. Registers itself as a pre-step of `world`
  // and removes it when destroyed; the world must outlive the controller.
  JointPositionController(World& world, Body& body, const std::vector<std::string>& joints,
                          double gain = 20.0);
  ~JointPositionController();
  JointPositionController(const JointPositionController&) = delete;
  JointPositionController& operator=(const JointPositionController&) = delete;

  void setTarget(const std::string& joint, double position);
  double target(const std::string& joint) const;
  // Largest |target - position| over the controlled joints (rad or m).
  double maxError() const;

 private:
  struct Channel {
    const Joint* joint;
    internal::JointVelocityMotor* motor;
    double target;
  };
  const Channel& channel(const std::string& joint) const;
  void update(double dt);

  Body& body_;
  World& world_;
  double gain_;
  int pre_step_ = -1;
  std::vector<Channel> channels_;
};

}  // namespace orangesim::sim
