// sim: the underactuated five-finger hand's drive. Each actuator winds a tendon that runs over a
// pulley at every joint of its fingers; tension T gives each joint the torque T * r_i against a
// return spring k * q. Nothing couples the joints but the tendon: when a proximal phalanx is
// stopped by the object, the tendon keeps pulling the distal ones, which wrap around it.
#pragma once

#include <string>
#include <vector>

#include "sim/world.h"

namespace orangesim::sim {

// Pulleys and springs follow the measured prototype in shared/PHYSICS.md (8/6/4 mm,
// 0.02 N*m/rad). The motors are ROBOT.md's: 2.0 N*m on a spool of 5 cm radius (the one number
// the published data does not give) is 40 N of tendon tension, shared equally by the tendons
// of a motor; the tendon speed makes the joints flex at about ROBOT.md's 3.4 rad/s.
struct HandSettings {
  std::vector<double> pulley_radii{0.008, 0.006, 0.004};  // m, proximal to distal
  double spring = 0.02;              // N*m/rad per joint, returns the finger open
  double max_tension = 40.0;         // N per motor, split equally among its tendons
  double tendon_speed = 0.06;        // m/s of tendon the motor winds at full speed
  double tendon_stiffness = 3000.0;  // N/m: tension per metre of stretch
};

// One actuator: a motor winding one tendon per finger it drives (the middle, ring and little
// fingers share one motor through a whiffletree: equal tension in each tendon).
struct HandActuator {
  std::string name;
  std::vector<std::vector<std::string>> fingers;  // joint names, proximal first, per finger
};

class UnderactuatedHandController {
 public:
  UnderactuatedHandController(World& world, Body& body, std::vector<HandActuator> actuators,
                              HandSettings settings = {});
  ~UnderactuatedHandController();
  UnderactuatedHandController(const UnderactuatedHandController&) = delete;
  UnderactuatedHandController& operator=(const UnderactuatedHandController&) = delete;

  // The Hey5-like hand of robots/: thumb; index; middle + ring + little (joint prefix `prefix`).
  static std::vector<HandActuator> hey5Actuators(const std::string& prefix = "");
  // The same with only the fingers `body` has (a variant may have fewer: scene/morphology.h);
  // an actuator left without fingers goes. Throws Error for a finger with some of its joints.
  static std::vector<HandActuator> hey5ActuatorsOf(const Body& body,
                                                   const std::string& prefix = "");

  void close();  // wind the tendons until the motors stall at max tension
  void open();   // unwind; the springs open the fingers

  // Tendon tension of finger f of actuator a in the last step (N).
  double tension(std::size_t actuator, std::size_t finger) const;

 private:
  struct Finger {
    std::vector<const Joint*> joints;
    double tension = 0;
  };
  struct Channel {
    HandActuator spec;
    std::vector<Finger> fingers;
    double wound = 0;  // m of tendon wound onto the spool
  };
  double stretch(const Finger& f, double wound) const;
  void update(double dt);

  World& world_;
  Body& body_;
  HandSettings settings_;
  std::vector<Channel> channels_;
  bool closing_ = false;
  int pre_step_ = -1;
};

}  // namespace orangesim::sim
