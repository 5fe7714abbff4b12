#include "sim/scene.h"

#include "sim/ycb_object.h"

namespace orangesim::sim {

SceneModel::SceneModel(SceneDescription description) : description_(std::move(description)) {
  for (const SceneBody& b : description_.bodies) urdfs_.push_back(loadObjectUrdf(b.urdf));
}

const UrdfFile& SceneModel::urdf(const std::string& body) const {
  for (std::size_t i = 0; i < description_.bodies.size(); ++i) {
    if (description_.bodies[i].name == body) return urdfs_[i];
  }
  throw Error("the scene has no body named '" + body + "'");
}

std::unique_ptr<World> SceneModel::build() const {
  auto world = std::make_unique<World>(description_.physics);
  for (const SceneBox& box : description_.boxes)
    world->addStaticBox(box.name, box.size, box.pose, box.friction);
  for (std::size_t i = 0; i < description_.bodies.size(); ++i) {
    const SceneBody& d = description_.bodies[i];
    Body& body = world->addBody(urdfs_[i], d.pose, d.fixed_base, d.name);
    if (d.lateral_friction >= 0) {
      for (int link = -1; link < int(body.linkNames().size()) - 1; ++link)
        body.setLateralFriction(link, d.lateral_friction);
    }
    for (const auto& [link, c] : d.contacts)
      body.setFriction(link.empty() ? -1 : body.linkIndex(link), c.lateral, c.rolling, c.spinning);
    for (const auto& [joint, q] : d.joints) body.resetJoint(joint, q);
  }
  return world;
}

}  // namespace orangesim::sim
