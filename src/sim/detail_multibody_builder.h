// sim (internal): turning a checked URDF into a btMultiBody with colliders, joint limits and
// the Body index that World hands out. Used by World only.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/body.h"
#include "sim/urdf_loader.h"
#include "sim/world_settings.h"

class btCollisionShape;
class btCollisionObject;
class btMultiBody;
class btMultiBodyConstraint;
class btMultiBodyDynamicsWorld;

namespace orangesim::sim::internal {

// Everything Bullet keeps raw pointers to; World deletes it after the Bullet world lets go.
struct BulletStorage {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btMultiBody>> multibodies;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
};

// Builds `urdf` into `world` with the root link frame at `base_pose`; fills `body`. The joints
// named in `locked` are built rigid at the position given (Joint::locked); throws Error naming
// one that is not a moving joint of the URDF.
void buildMultiBody(const UrdfFile& urdf, const Pose& base_pose, bool fixed_base,
                    const std::map<std::string, double>& locked, const WorldSettings& settings,
                    btMultiBodyDynamicsWorld& world, BulletStorage& storage, Body& body);

// Inertial frame of a link (COM, principal axes) in its link frame, and the principal moments.
// Throws Error naming the link when the tensor is not positive.
void principalInertia(const urdf::Link& link, const std::string& origin, Pose& com_in_link,
                      Eigen::Vector3d& moments, double& mass);

}  // namespace orangesim::sim::internal
