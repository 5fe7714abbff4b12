#include "scenario/hold_file.h"

#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <urdf_model/model.h>

#include "core/error.h"
#include "scenario/detail_fields.h"
#include "scenario/readers.h"
#include "scene/robot_model.h"
#include "scene/robot_scene.h"
#include "sim/urdf_loader.h"

namespace orangesim::scenario {
namespace {

namespace fs = std::filesystem;
using namespace internal;
using scene::Effector;

// object: an id under project_root/objects/ or a path to a URDF, relative to the file.
std::string holdObjectUrdf(const Config& c, const std::string& project_root) {
  const std::string object = c.text("object");
  const fs::path as_path = fs::path(c.origin()).parent_path() / object;
  const std::string urdf = object.size() > 5 && object.substr(object.size() - 5) == ".urdf"
                               ? as_path.lexically_normal().string()
                               : scene::objectUrdfPath(project_root, object);
  if (!fileExists(urdf)) throw Error(c.where("object") + ": no URDF at " + urdf);
  return urdf;
}

void readTable(const Config& c, trial::HoldScenario& s) {
  const Config table = c.section("table");
  table.allowOnly({"height", "center", "size", "friction"});
  s.table_height = inRange(table, "height", s.table_height, -1, 2, "m");
  if (table.has("center")) {
    const auto v = table.numbers("center", 2);
    s.table_center = {v[0], v[1]};
  }
  s.table_size = table.vector3("size", s.table_size);
  if (!(s.table_size.minCoeff() >= 0.01 && s.table_size.maxCoeff() <= 10))
    throw Error(table.where("size") + ": each side must lie in [0.01, 10] m");
  s.table_friction = inRange(table, "friction", s.table_friction, 0, 10, "(friction coefficient)");
}

// contacts: {"effector/LINK" or "object/LINK": {lateral, rolling, spinning}}; a bare body name
// is its root link. Unknown links are reported when the scene is built.
void readContacts(const Config& c, trial::HoldScenario& s) {
  const Config contacts = c.section("contacts");
  for (const std::string& key : contacts.keys()) {
    const std::size_t slash = key.find('/');
    const std::string body = key.substr(0, slash);
    if (body != "object" && body != "effector")
      throw Error(contacts.where(key) + ": expected object/LINK or effector/LINK");
    const Config entry = contacts.section(key);
    entry.allowOnly({"lateral", "rolling", "spinning"});
    sim::LinkContact lc;
    // -1: the URDF's (or Bullet's) value; a value given must be a coefficient.
    lc.lateral = entry.has("lateral") ? inRange(entry, "lateral", 0, 0, 10, "") : -1;
    lc.rolling = entry.has("rolling") ? inRange(entry, "rolling", 0, 0, 1, "m") : -1;
    lc.spinning = entry.has("spinning") ? inRange(entry, "spinning", 0, 0, 1, "m") : -1;
    std::string link = slash == std::string::npos ? "" : key.substr(slash + 1);
    s.contacts[body][link] = lc;
  }
}

// grasp {position, approach, axis}. Gripper TCP: x = approach, y = closing. Hand TCP: y =
// approach, x = along the fingers.
Pose readGrasp(const Config& c, Effector effector) {
  const Config grasp = c.section("grasp");
  grasp.allowOnly({"position", "approach", "axis"});
  Pose p = Pose::Identity();
  p.translate(grasp.vector3("position"));
  const bool gripper = effector == Effector::kGripper;
  // Each vector's own key in the message: a zero approach is the approach's fault.
  const Eigen::Vector3d approach = grasp.vector3("approach"), axis = grasp.vector3("axis");
  if (approach.norm() < 1e-9) throw Error(grasp.where("approach") + ": is zero");
  if (axis.norm() < 1e-9) throw Error(grasp.where("axis") + ": is zero");
  p.rotate(frameFromAxes(approach, gripper ? 0 : 1, axis, gripper ? 1 : 0, grasp.where("axis")));
  return p;
}

void readMotion(const Config& c, trial::HoldScenario& s) {
  const Config motion = c.section("motion");
  motion.allowOnly({"pregrasp", "approach_speed", "opening", "close_time", "lift", "lift_speed"});
  s.pregrasp =
      inRange(motion, "pregrasp", s.effector == Effector::kGripper ? 0.15 : 0.10, 0, 0.5, "m");
  s.approach_speed = inRange(motion, "approach_speed", s.approach_speed, 0.001, 1.0, "m/s");
  s.gripper_opening = inRange(motion, "opening", s.gripper_opening, 0, 0.1, "m per finger");
  s.close_time = inRange(motion, "close_time", s.close_time, 0.01, 10, "s");
  s.lift = inRange(motion, "lift", s.lift, 0, 1.0, "m");
  s.lift_speed = inRange(motion, "lift_speed", s.lift_speed, 0.001, 1.0, "m/s");
  checkPhaseTime(motion, "lift_speed", s.lift / s.lift_speed, "the lift (lift / lift_speed)");
}

// The joints a robot view sets, checked against the robot's URDF as the file is read: a name it
// does not have, or a position outside the joint's limits, is the key's error.
std::map<std::string, double> robotViewJoints(const Config& joints, const std::string& root) {
  std::map<std::string, double> out;
  if (joints.keys().empty()) return out;
  const sim::UrdfFile robot = sim::loadUrdf(scene::RobotModel::urdfPath(root));
  for (const std::string& name : joints.keys()) {
    const double position = joints.number(name);
    const urdf::JointConstSharedPtr j = robot.model->getJoint(name);
    if (!j || j->type == urdf::Joint::FIXED)
      throw Error(joints.where(name) + ": the robot (" + robot.path + ") has no moving joint '" +
                  name + "'");
    if (j->limits && j->type != urdf::Joint::CONTINUOUS &&
        (position < j->limits->lower || position > j->limits->upper))
      throw Error(fmt::format("{}: {} is outside the joint's limits [{:.4g}, {:.4g}]",
                              joints.where(name), position, j->limits->lower, j->limits->upper));
    out[name] = position;
  }
  return out;
}

}  // namespace

trial::HoldScenario parseHoldScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_position", "object_yaw", "object_friction",
               "object_properties", "effector_friction", "gripper_force", "contacts", "effector",
               "grasp", "table", "motion", "physics", "judge", "hand", "camera", "morphology"});
  trial::HoldScenario s;
  s.name = scenarioName(c);
  try {
    s.effector = scene::parseEffector(c.text("effector"));
  } catch (const Error& e) {
    throw Error(c.where("effector") + ": " + e.what());
  }
  s.object_urdf = holdObjectUrdf(c, project_root);
  readTable(c, s);
  const auto xy = c.numbers("object_position", 2);
  s.object_pose = Pose::Identity();
  s.object_pose.translate(Eigen::Vector3d(xy[0], xy[1], s.table_height + 0.001));
  s.object_pose.rotate(Eigen::AngleAxisd(c.number("object_yaw", 0.0), Eigen::Vector3d::UnitZ()));
  const ObjectAndEffector keys = readObjectAndEffector(c);
  applyObjectAndEffector(keys, s);
  s.morphology = keys.morphology;
  readContacts(c, s);
  s.grasp = readGrasp(c, s.effector);
  readMotion(c, s);
  // The hand's 10-20 g phalanges need a finer step than the gripper (PHYSICS.md).
  sim::WorldSettings physics;
  if (s.effector == Effector::kHand) physics.time_step = 1.0 / 1000;
  s.physics = readPhysics(c.section("physics"), physics);
  s.judge = readJudge(c.section("judge"));
  s.hand = readHand(c.section("hand"), s.hand);
  return s;
}

trial::HoldScenario loadHoldScenario(const std::string& path, const std::string& project_root,
                                     const std::vector<ConfigOverride>& overrides) {
  return parseHoldScenario(Config::load(path).withOverrides(overrides), project_root);
}

bool isRobotHoldScenario(const Config& c) { return c.text("effector", "") == "robot_gripper"; }

trial::RobotHoldScenario parseRobotHoldScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_friction", "effector", "grasp_height", "table", "motion",
               "physics", "judge"});
  trial::RobotHoldScenario s;
  s.name = scenarioName(c);
  s.object_id = objectId(c, project_root);
  if (c.has("object_friction"))
    s.object_friction = inRange(c, "object_friction", 0, 0, 10, "(friction coefficient)");
  s.grasp_height = inRange(c, "grasp_height", s.grasp_height, 0, 0.5, "m above the table top");
  s.table_height = robotTableHeight(c, s.table_height);
  const Config motion = c.section("motion");
  motion.allowOnly({"close_time", "lift", "lift_speed"});
  s.close_time = inRange(motion, "close_time", s.close_time, 0.01, 10, "s");
  s.lift = inRange(motion, "lift", s.lift, 0, 1.0, "m");
  s.lift_speed = inRange(motion, "lift_speed", s.lift_speed, 0.001, 1.0, "m/s");
  checkPhaseTime(motion, "lift_speed", s.lift / s.lift_speed, "the lift (lift / lift_speed)");
  s.physics = readPhysics(c.section("physics"));
  s.judge = readJudge(c.section("judge"));
  return s;
}

bool isRobotViewScenario(const Config& c) { return c.text("effector", "") == "robot_view"; }

scene::RobotViewScenario parseRobotViewScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_position", "object_yaw", "effector", "table", "joints",
               "settle_time", "camera"});
  scene::RobotViewScenario s;
  s.name = scenarioName(c);
  s.object_id = objectId(c, project_root);
  if (c.has("object_position")) {
    const auto xy = c.numbers("object_position", 2);
    s.object_position = {xy[0], xy[1]};
  }
  s.object_yaw = c.number("object_yaw", s.object_yaw);
  s.table_height = robotTableHeight(c, s.table_height);
  for (const auto& [name, position] : robotViewJoints(c.section("joints"), project_root))
    s.joints[name] = position;
  s.settle_time = inRange(c, "settle_time", s.settle_time, 0, 30, "s");
  return s;
}

}  // namespace orangesim::scenario
