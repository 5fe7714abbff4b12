// sim: a scene description (static boxes, URDF bodies with poses, joint positions and friction
// overrides, physics settings) and the SceneModel that parses its URDFs once and builds as many
// identical Worlds from it as asked — so a trial, the camera and the planner see the same scene.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/pose.h"
#include "sim/urdf_loader.h"
#include "sim/world.h"
#include "sim/world_settings.h"

namespace orangesim::sim {

struct SceneBox {
  std::string name;
  Eigen::Vector3d size{1, 1, 1};  // m, full extents
  Pose pose = Pose::Identity();   // centre, world
  double friction = 1.0;
  Eigen::Vector4f rgba = World::woodColour();  // for pictures
};

// A body's physical properties as a scenario overrides them (the sweeps' object keys); a negative
// value keeps the URDF's. `mass` (kg) replaces the body's total mass and `mass_scale` multiplies
// it, each link's mass and inertia scaled alike (the shape, and so the centre of mass, stay).
struct BodyProperties {
  double rolling_friction = -1, spinning_friction = -1;
  double mass = -1, mass_scale = -1;
};

struct SceneBody {
  std::string name;
  std::string urdf;              // path
  Pose pose = Pose::Identity();  // root link frame, world
  bool fixed_base = false;
  double lateral_friction = -1;          // overrides every link's when >= 0
  std::map<std::string, double> joints;  // initial joint positions (rad or m)
  // Joints built rigid at their position in `joints` (0 where none is given): a part that holds
  // still through a scene (the idle arm of a trial) then costs the solver nothing. They read as
  // joints (Joint::locked) but cannot be moved or controlled.
  std::set<std::string> locked_joints;
  // Overrides of the URDF's <contact> coefficients by link name ("" = root), applied after
  // lateral_friction; a negative coefficient keeps the URDF's.
  std::map<std::string, LinkContact> contacts;
  BodyProperties properties;  // applied after lateral_friction and contacts
  // The URDF parsed already (a robot model shared by many scenes); empty: parse `urdf`.
  std::shared_ptr<const UrdfFile> parsed;
};

// A static box, and a body with nothing overridden (the fields the others keep their defaults).
SceneBox sceneBox(const std::string& name, const Eigen::Vector3d& size, const Pose& pose,
                  double friction = 1.0);
SceneBody sceneBody(const std::string& name, const std::string& urdf, const Pose& pose,
                    bool fixed_base = false, double lateral_friction = -1);

struct SceneDescription {
  WorldSettings physics;
  std::vector<SceneBox> boxes;
  std::vector<SceneBody> bodies;
};

// Adds body `d`, built from `urdf` (its parsed file), to `world` with its friction overrides and
// joint positions: what SceneModel::build does for each of its bodies, for a body that must come
// into a world after it has been built (placed where a link of another body has moved to).
Body& addSceneBody(World& world, const SceneBody& d, const UrdfFile& urdf);

// Immutable once built; build() may be called from several threads.
class SceneModel {
 public:
  // Parses and checks every URDF now; throws Error naming the file at fault.
  explicit SceneModel(SceneDescription description);

  const SceneDescription& description() const { return description_; }
  const UrdfFile& urdf(const std::string& body) const;

  // A fresh world in the described initial state.
  std::unique_ptr<World> build() const;

 private:
  SceneDescription description_;
  std::vector<UrdfFile> urdfs_;  // parallel to description_.bodies
};

}  // namespace orangesim::sim
