// sim: the numbers that configure a Bullet world, with robotics defaults (shared/PHYSICS.md):
// scenarios override them; tests and benchmarks vary them.
#pragma once

#include <Eigen/Core>

namespace orangesim::sim {

struct WorldSettings {
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, world frame (z up)
  double time_step = 1.0 / 240.0;            // s, one World::step()
  int substeps = 1;                          // internal Bullet steps per time step
  int solver_iterations = 50;                // Bullet's default 10 caps grip forces (PHYSICS.md)
  // Stop iterating once no row changes a velocity by more than sqrt(this) (m/s or rad/s); 0: always
  // run all iterations. With full warm starting a steady hold then needs 2 to 4 iterations.
  double solver_residual = 1e-8;
  double contact_erp = 0.08;   // m_erp2: contact error reduction
  double friction_erp = 0.08;  // m_frictionERP
  double global_cfm = 0.0;     // constraint force mixing
  double linear_slop = 1e-5;   // m
  double warm_start = 0.1;     // warm-starting factor of rigid-body contacts
  // Warm-starting factor of multibody rows (motors, limits, contacts): each step starts from this
  // fraction of the last step's impulses. 1 lets a steady hold converge in a few iterations.
  double articulated_warm_start = 1.0;
  // The same for multibody contacts, whose friction rows Bullet starts from zero (and normal rows
  // often too); friction directions are then cached per contact point. 0: Bullet's behaviour.
  double friction_warm_start = 1.0;
  // The same for the spinning and rolling rows (needs friction_warm_start): the free gripper's
  // hold of the can needs 6 iterations a step instead of 43, the whole robot's 2.7 instead of 19
  // (docs/RESULTS.md has what it does to the hand holds' slip).
  double torsional_warm_start = 1.0;
  bool split_impulse = false;       // on, joint-limit overshoots are never corrected
  bool friction_anchors = true;     // CF_HAS_FRICTION_ANCHOR on every collider
  int multipoint_iterations = 3;    // convex-convex perturbation; 0 = one contact point per pair
  double collision_margin = 0.001;  // m, on every convex shape
  // Joints slower than this (rad/s or m/s) get no damping row: the damping force there is below
  // damping * rest speed (1e-6 N*m for the hand), and each row costs a pass over the multibody.
  double damping_rest_speed = 1e-4;
  // Joint rows (servo, damping, limit) and contact rows reuse their multibody's responses
  // M^-1 J^T while no joint position they depend on has moved more than this (rad or m) since
  // they were computed; 0: every step. A servoed float joint holding still jitters by about
  // 1.5e-6 rad, and the float responses themselves differ by 1e-4 relative between two ways of
  // computing them, so 1e-5 changes them by less than their own rounding.
  double response_reuse_tolerance = 1e-5;
  // Health limits: beyond them a step throws SimulationError.
  double max_linear_speed = 20.0;    // m/s
  double max_angular_speed = 200.0;  // rad/s
  double max_penetration = 0.02;     // m
};

}  // namespace orangesim::sim
