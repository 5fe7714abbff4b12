#include "scene/robot_scene.h"

#include <memory>

namespace orangesim::scene {

sim::SceneDescription robotAtTable(const RobotModel& robot, double table_height,
                                   const std::vector<std::pair<std::string, double>>& joints,
                                   const sim::WorldSettings& physics) {
  sim::SceneDescription d;
  d.physics = physics;
  const sim::SceneBox table =
      sim::sceneBox("table", {kTableLength, kTableWidth, kTableThickness},
                    poseAt(kTableCenterX, 0, table_height - kTableThickness / 2));
  // The base's underside is 5 cm above the floor, outside the planner's margin. Grey, so that
  // the table stands out in pictures.
  sim::SceneBox floor = sim::sceneBox("floor", {6, 6, 0.02}, poseAt(0, 0, -0.01));
  floor.rgba = Eigen::Vector4f(0.35f, 0.35f, 0.37f, 1.0f);
  d.boxes = {table, floor};
  sim::SceneBody body = sim::sceneBody(robot::kBody, robot.urdf().path, Pose::Identity(), true);
  body.parsed = std::make_shared<const sim::UrdfFile>(robot.urdf());
  for (const auto& [name, position] : joints) body.joints[name] = position;
  d.bodies.push_back(body);
  return d;
}

std::string objectUrdfPath(const std::string& project_root, const std::string& id) {
  return project_root + "/objects/" + id + "/" + id + ".urdf";
}

sim::SceneBody objectOnTable(const std::string& urdf, double x, double y, double yaw,
                             double table_height, double friction) {
  Pose pose = poseAt(x, y, table_height + 0.001);
  pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return sim::sceneBody(kObjectBody, urdf, pose, false, friction);
}

}  // namespace orangesim::scene
