#include "trial/variants.h"

#include "core/log.h"
#include "scene/free_effector.h"
#include "scene/robot_scene.h"
#include "sim/urdf_loader.h"

namespace orangesim::trial {

void useVariants(HoldScenario& sc, const std::string& root, const std::string& dir) {
  const std::string effector = scene::effectorModel(sc.effector, root).urdf;
  const std::string variant = scene::morphologyVariant(effector, sc.morphology, dir);
  sc.effector_variant = variant == effector ? "" : variant;
  const std::string object = scene::scaledObjectVariant(sc.object_urdf, sc.object_scale, dir);
  sc.object_variant = object == sc.object_urdf ? "" : object;
}

void useObjectVariants(RobotTrialScenario& sc, const std::vector<std::string>& objects,
                       const std::string& root, const std::string& dir) {
  sc.object_variants.clear();
  if (sc.object_scale == 1.0) return;
  for (const std::string& id : objects)
    sc.object_variants[id] =
        scene::scaledObjectVariant(scene::objectUrdfPath(root, id), sc.object_scale, dir);
}

std::shared_ptr<const scene::RobotModel> robotVariant(const scene::Morphology& m,
                                                      const std::string& root,
                                                      const std::string& dir) {
  if (m.isDefault()) return std::make_shared<const scene::RobotModel>(root);
  const std::string path = scene::morphologyVariant(scene::RobotModel::urdfPath(root), m, dir);
  log().info("robot: morphology {}: {}", m.describe(), path);
  return std::make_shared<const scene::RobotModel>(sim::loadUrdf(path));
}

}  // namespace orangesim::trial
