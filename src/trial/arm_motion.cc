#include "trial/arm_motion.h"

#include <cmath>

namespace orangesim::trial {

void followTrajectory(sim::World& world, sim::JointPositionController& servos,
                      const plan::KinematicChain& chain, const plan::Trajectory& t, double settle) {
  const double dt = world.settings().time_step;
  auto command = [&](const plan::JointVector& q) {
    for (int k = 0; k < chain.dof(); ++k)
      servos.setTarget(chain.joints()[std::size_t(k)].name, q[k]);
  };
  const long steps = long(std::ceil(t.duration() / dt));
  for (long i = 1; i <= steps; ++i) {
    command(t.at(double(i) * dt));
    world.step();
  }
  command(t.points.back());
  for (double waited = 0; waited < settle && servos.maxError() > 1e-3; waited += dt) world.step();
}

}  // namespace orangesim::trial
