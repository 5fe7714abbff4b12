// sim: one body of a world — a robot, an object or a free-floating end effector — as a Bullet
// multibody built from a URDF, with its links and joints by name. Owned by World.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/pose.h"

class btMultiBody;
class btMultiBodyLinkCollider;
class btCollisionShape;

class btMultiBodyDynamicsWorld;

namespace orangesim::sim {

struct UrdfFile;
struct WorldSettings;
class Body;
namespace internal {
struct BulletStorage;
class JointVelocityMotor;
void buildMultiBody(const UrdfFile& urdf, const Pose& base_pose, bool fixed_base,
                    const std::map<std::string, double>& locked, const WorldSettings& settings,
                    btMultiBodyDynamicsWorld& world, BulletStorage& storage, Body& body);
}  // namespace internal

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

// A URDF joint and the Bullet link it moves. Limits in rad or m, effort in N*m or N, velocity
// in rad/s or m/s; continuous joints have infinite limits.
struct Joint {
  std::string name;
  std::string child_link;
  JointType type = JointType::kFixed;
  int link = -1;  // Bullet link index (the child link's)
  double lower = 0, upper = 0, effort = 0, velocity = 0, damping = 0;
  // Built rigid at locked_position (SceneBody::locked_joints): a fixed joint (type kFixed) that
  // reads as the moving one it stands for, held there.
  bool locked = false;
  double locked_position = 0;
  bool moves() const { return type != JointType::kFixed; }
};

class Body {
 public:
  const std::string& name() const { return name_; }
  btMultiBody* multibody() const { return multibody_; }
  bool fixedBase() const;

  // -1 for the root link; throws Error for an unknown name.
  int linkIndex(const std::string& link) const;
  const std::vector<std::string>& linkNames() const { return link_names_; }  // root first
  const Joint& joint(const std::string& name) const;
  bool hasJoint(const std::string& name) const { return joint_index_.count(name) > 0; }
  // While a controller's velocity servo drives a joint, the servo's own velocity loop damps it,
  // so the joint's URDF damping row is left out of the solver: on the 39-DoF robot each such row
  // costs as much as the servo. Controllers set this when they take a joint and clear it after.
  void setServoed(const Joint& joint, bool servoed);
  const std::vector<Joint>& joints() const { return joints_; }

  // The link's URDF frame in the world (not its centre of mass).
  Pose linkPose(const std::string& link) const;
  Pose linkPose(int index) const;
  // The link's centre of mass in the world (m).
  Eigen::Vector3d centerOfMass(int index) const;
  // Total mass (kg).
  double mass() const;
  // Multiplies every link's mass and inertia by `factor` (> 0): the same shape, heavier.
  void scaleMass(double factor);
  // The root link's inertia about its centre of mass, world frame (kg m^2).
  Eigen::Matrix3d baseInertia() const;
  // A force (N) and torque (N m) on the root link's centre of mass, world frame, for the next
  // internal step only (Bullet clears them after each): call it from a World pre-step.
  void applyBaseWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque);

  // A locked joint reads its locked position and no velocity.
  double jointPosition(const std::string& joint) const;
  double jointVelocity(const std::string& joint) const;
  // Teleports a joint (before a trial starts; not during one); throws Error for a locked one.
  void resetJoint(const std::string& joint, double position, double velocity = 0);

  Eigen::Vector3d baseLinearVelocity() const;
  // World-frame bounding box of all colliders (m). Bullet bounds a turned shape by its turned
  // local box, so it can reach centimetres past the shape itself.
  Eigen::AlignedBox3d worldBounds() const;
  // The height (m, world z) of the body's lowest point: exact for convex shapes (their support
  // point, collision margin included), for judging heights above a table.
  double lowestZ() const;

  // Friction coefficients of one link's collider (-1: root); a negative coefficient keeps the
  // current one. Bullet multiplies the two bodies' lateral coefficients in a contact.
  void setFriction(int link, double lateral, double rolling, double spinning);
  void setLateralFriction(int link, double lateral);
  btMultiBodyLinkCollider* collider(int link) const;

  // The URDF the body was built from: visual shapes, colours and meshes for the renderer.
  const UrdfFile& urdf() const { return *urdf_; }

 private:
  friend class World;
  friend void internal::buildMultiBody(const UrdfFile&, const Pose&, bool,
                                       const std::map<std::string, double>&, const WorldSettings&,
                                       btMultiBodyDynamicsWorld&, internal::BulletStorage&, Body&);
  std::string name_;
  std::shared_ptr<const UrdfFile> urdf_;
  btMultiBody* multibody_ = nullptr;
  std::vector<std::string> link_names_;
  std::map<std::string, int> link_index_;
  std::vector<Joint> joints_;
  std::map<std::string, std::size_t> joint_index_;
  std::vector<Pose>
      com_in_link_;  // per link (root first): the inertial (COM) frame in the link frame
  std::vector<btMultiBodyLinkCollider*> colliders_;  // root first
  // Joint damping as velocity motors towards 0 whose force is capped at damping * |velocity|:
  // implicit, so light links with damping stay stable (an explicit -d*v torque on a 12 g
  // phalanx diverges at 1 kHz).
  struct DampingRow {
    const Joint* joint;
    internal::JointVelocityMotor* motor;
    bool servoed = false;  // a controller's servo drives the joint and damps it instead
  };
  std::vector<DampingRow> damping_;
  // Sets each damping row's bound for the coming step of dt: damping * |velocity| * dt, or no
  // row for a servoed joint or one slower than rest_speed.
  void updateDamping(double dt, double rest_speed);
};

}  // namespace orangesim::sim
