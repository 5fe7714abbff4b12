#include "trial/disturbance.h"

#include <cmath>

#include "core/units.h"

namespace orangesim::trial {
namespace {

// Steps the world with `wrench(t)` (force, torque; t from 0) on the object until `seconds` have
// passed or the object slips: returns the time it slipped, or a negative one.
double stepWith(sim::World& world, sim::Body& object, const std::function<Pose()>& tcp,
                double seconds, double slip_tolerance, double min_height,
                const std::function<std::pair<Eigen::Vector3d, Eigen::Vector3d>(double)>& wrench) {
  const Pose start = tcp().inverse() * object.linkPose(-1);
  const double t0 = world.time();
  const int id = world.addPreStep([&](double) {
    const auto [force, torque] = wrench(world.time() - t0);
    object.applyBaseWrench(force, torque);
  });
  double slipped = -1;
  while (world.time() - t0 < seconds) {
    try {
      world.step();
    } catch (...) {
      world.removePreStep(id);
      throw;
    }
    const Pose now = tcp().inverse() * object.linkPose(-1);
    if ((now.translation() - start.translation()).norm() > slip_tolerance ||
        object.lowestZ() < min_height) {
      slipped = world.time() - t0;
      break;
    }
  }
  world.removePreStep(id);
  return slipped;
}

}  // namespace

DisturbanceRecord disturb(sim::World& world, sim::Body& object, const std::function<Pose()>& tcp,
                          const DisturbanceSettings& s, double slip_tolerance, double min_height) {
  DisturbanceRecord r;
  r.ran = true;
  const double w = 2 * kPi * s.shake_frequency;
  const double duration = s.shake_cycles / s.shake_frequency;
  const double mass = object.mass();
  const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k % 3);
    const auto shake = [&](double t) {
      const double a = w * w * std::sin(w * t);
      if (k < 3)
        return std::make_pair(Eigen::Vector3d(mass * s.shake_amplitude * a * axis),
                              Eigen::Vector3d(Eigen::Vector3d::Zero()));
      return std::make_pair(Eigen::Vector3d(Eigen::Vector3d::Zero()),
                            Eigen::Vector3d(object.baseInertia() * axis * s.shake_angle * a));
    };
    if (stepWith(world, object, tcp, duration, slip_tolerance, min_height, shake) >= 0) {
      r.shake_failed = names[k];
      return r;
    }
    ++r.shakes_survived;
  }
  const double ramp = s.pull_max / s.pull_rate;
  const double slipped =
      stepWith(world, object, tcp, ramp, slip_tolerance, min_height, [&](double t) {
        return std::make_pair(Eigen::Vector3d(0, 0, -s.pull_rate * t),
                              Eigen::Vector3d(Eigen::Vector3d::Zero()));
      });
  r.pull_held_max = slipped < 0;
  r.pull_resisted = r.pull_held_max ? s.pull_max : s.pull_rate * slipped;
  return r;
}

}  // namespace orangesim::trial
