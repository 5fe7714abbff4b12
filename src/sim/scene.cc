#include "sim/scene.h"

#include "sim/ycb_object.h"

namespace orangesim::sim {

SceneModel::SceneModel(SceneDescription description) : description_(std::move(description)) {
  for (const SceneBody& b : description_.bodies)
    urdfs_.push_back(b.parsed ? *b.parsed : loadObjectUrdf(b.urdf));
}

const UrdfFile& SceneModel::urdf(const std::string& body) const {
  for (std::size_t i = 0; i < description_.bodies.size(); ++i) {
    if (description_.bodies[i].name == body) return urdfs_[i];
  }
  throw Error("the scene has no body named '" + body + "'");
}

SceneBox sceneBox(const std::string& name, const Eigen::Vector3d& size, const Pose& pose,
                  double friction) {
  SceneBox b;
  b.name = name;
  b.size = size;
  b.pose = pose;
  b.friction = friction;
  return b;
}

SceneBody sceneBody(const std::string& name, const std::string& urdf, const Pose& pose,
                    bool fixed_base, double lateral_friction) {
  SceneBody b;
  b.name = name;
  b.urdf = urdf;
  b.pose = pose;
  b.fixed_base = fixed_base;
  b.lateral_friction = lateral_friction;
  return b;
}

Body& addSceneBody(World& world, const SceneBody& d, const UrdfFile& urdf) {
  std::map<std::string, double> locked;
  for (const std::string& joint : d.locked_joints) {
    const auto q = d.joints.find(joint);
    locked[joint] = q == d.joints.end() ? 0.0 : q->second;
  }
  Body& body = world.addBody(urdf, d.pose, d.fixed_base, d.name, locked);
  if (d.lateral_friction >= 0) {
    for (int link = -1; link < int(body.linkNames().size()) - 1; ++link)
      body.setLateralFriction(link, d.lateral_friction);
  }
  for (const auto& [link, c] : d.contacts)
    body.setFriction(link.empty() ? -1 : body.linkIndex(link), c.lateral, c.rolling, c.spinning);
  const BodyProperties& p = d.properties;
  for (int link = -1; link < int(body.linkNames().size()) - 1; ++link)
    body.setFriction(link, -1, p.rolling_friction, p.spinning_friction);
  if (p.mass > 0) body.scaleMass(p.mass / body.mass());
  if (p.mass_scale > 0) body.scaleMass(p.mass_scale);
  for (const auto& [joint, q] : d.joints)
    if (!locked.count(joint)) body.resetJoint(joint, q);
  return body;
}

std::unique_ptr<World> SceneModel::build() const {
  auto world = std::make_unique<World>(description_.physics);
  for (const SceneBox& box : description_.boxes)
    world->addStaticBox(box.name, box.size, box.pose, box.friction, box.rgba);
  for (std::size_t i = 0; i < description_.bodies.size(); ++i)
    addSceneBody(*world, description_.bodies[i], urdfs_[i]);
  return world;
}

}  // namespace orangesim::sim
