// sim: the Bullet world of one trial — a btMultiBodyDynamicsWorld with its settings, static
// boxes (table, planes), bodies built from URDFs, a fixed-step loop with pre-step callbacks for
// controllers, and health checks. Not thread-safe; parallel trials each own a World.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/pose.h"
#include "sim/body.h"
#include "sim/urdf_loader.h"
#include "sim/world_settings.h"

class btMultiBodyDynamicsWorld;
class btCollisionObject;

namespace orangesim::sim {

// A physics blow-up (NaN, runaway speed, deep penetration), naming the body and the value.
class SimulationError : public Error {
 public:
  using Error::Error;
};

// Where a ray meets a collider first (World::firstHit).
struct RayHit {
  std::string body, link;  // link "" for a static box or a body's base collider
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, world
};

// One contact point between two colliders, world frame.
struct ContactPoint {
  std::string body_a, link_a, body_b, link_b;
  Eigen::Vector3d position;  // m, on body b
  Eigen::Vector3d normal;    // on body b, pointing towards a
  double distance = 0;       // m, negative when penetrating
  double normal_force = 0;   // N, from the last step's impulse
  double friction = 0;       // the contact's Coulomb coefficient (Bullet: the two bodies' product)
};

class World {
 public:
  explicit World(const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSettings& settings() const { return settings_; }
  double time() const { return time_; }  // s since construction

  // The colour pictures give a static box unless told otherwise: the table's wood.
  static Eigen::Vector4f woodColour() { return {0.62f, 0.52f, 0.40f, 1.0f}; }
  // A static box of full `size` (m) centred at `pose`; lateral friction `friction`; drawn in
  // `rgba` (it plays no part in the physics).
  void addStaticBox(const std::string& name, const Eigen::Vector3d& size, const Pose& pose,
                    double friction = 1.0, const Eigen::Vector4f& rgba = woodColour());
  struct StaticBox {
    std::string name;
    Eigen::Vector3d size;  // m, full extents
    Pose pose;             // of its centre
    Eigen::Vector4f rgba;  // for pictures
  };
  const std::vector<StaticBox>& staticBoxes() const { return static_boxes_; }

  // Builds a multibody from a checked URDF with its root link frame at `base_pose`, the joints
  // named in `locked` rigid at the positions given (Joint::locked). Names must be unique in the
  // world; throws Error naming the URDF and the link or joint at fault.
  Body& addBody(const UrdfFile& urdf, const Pose& base_pose, bool fixed_base,
                const std::string& name, const std::map<std::string, double>& locked = {});
  Body& body(const std::string& name);
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }

  // Runs before every internal Bullet step with that step's dt: controllers apply torques and
  // motor targets here (Bullet clears joint torques after each step). Returns an id for
  // removePreStep (controllers remove theirs when destroyed).
  int addPreStep(std::function<void(double dt)> callback);
  void removePreStep(int id);

  // Advances one time step (settings().time_step); throws SimulationError on a blow-up.
  void step();
  // Steps until `seconds` more have passed (rounded to whole steps).
  void stepFor(double seconds);

  // Current contacts, optionally only those between two bodies (by name; "" = any).
  std::vector<ContactPoint> contacts(const std::string& body_a = "",
                                     const std::string& body_b = "") const;

  // The least distance (m, negative where they overlap) between a collider of body `a` and one
  // of body `b` as the bodies stand now, also after Body::resetJoint without a step; nullopt
  // where none comes within `within` m. A query of Bullet's narrow phase: nothing moves, no
  // contact is made.
  std::optional<double> nearestDistance(const std::string& a, const std::string& b,
                                        double within) const;

  // The first collider the segment from `from` to `to` (world, m) meets, as of the last step;
  // nullopt where it meets none.
  std::optional<RayHit> firstHit(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  // Solver iterations per solved island and step, mean since construction: how well warm
  // starting works (at most settings().solver_iterations).
  double meanSolverIterations() const;

  btMultiBodyDynamicsWorld& bullet();

 private:
  struct Impl;
  void checkHealth() const;

  WorldSettings settings_;
  std::unique_ptr<Impl> impl_;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<StaticBox> static_boxes_;
  std::vector<std::pair<int, std::function<void(double)>>> pre_steps_;
  int next_pre_step_ = 0;
  double time_ = 0;
};

}  // namespace orangesim::sim
