// trial: how good a grasp is from its contacts, beyond held or not: the Ferrari-Canny epsilon
// (L1) and the volume of the grasp wrench space's convex hull (qhull), each contact's friction
// cone linearised. The judge computes both from the contacts at the start of the hold.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace orangesim::trial {

using Wrench = Eigen::Matrix<double, 6, 1>;  // force (N), then torque divided by a length (N)

// A contact on the object: where (world, m), the unit normal along which the finger pushes (into
// the object), and its Coulomb coefficient.
struct QualityContact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double friction = 0;
};

struct GraspQuality {
  // The radius of the largest ball about the origin inside the hull of the contact wrenches
  // (unit normal forces); 0 when the origin is not strictly inside (no force closure).
  double epsilon = 0;
  double volume = 0;  // the hull's 6-volume; 0 for wrenches that do not span six dimensions
  int contacts = 0;
  double torque_scale = 0;  // m: torques are divided by this (the farthest contact from the centre)
};

// The wrenches of unit normal force along each of a cone's `edges` edges (a frictionless
// contact's only along its normal), about `centre` (the object's centre of mass), torques
// divided by `torque_scale` (m) so that they weigh like forces.
std::vector<Wrench> contactWrenches(const std::vector<QualityContact>& contacts,
                                    const Eigen::Vector3d& centre, double torque_scale,
                                    int edges = 8);

// Epsilon and volume of the convex hull of `wrenches`. Throws Error when qhull fails on a set
// that does span six dimensions.
GraspQuality wrenchHullQuality(const std::vector<Wrench>& wrenches);

// Both, for contacts on an object with centre of mass `centre`: the torque scale is the
// distance of the farthest contact from it (Ferrari and Canny's choice, which makes epsilon
// independent of the object's size).
GraspQuality graspQuality(const std::vector<QualityContact>& contacts,
                          const Eigen::Vector3d& centre, int edges = 8);

}  // namespace orangesim::trial
