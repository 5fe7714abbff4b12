#include "experiment/scenario_io.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace orangesim::experiment {
namespace fs = std::filesystem;

namespace {

double nonNegative(const Config& c, const std::string& key, double fallback) {
  const double v = c.number(key, fallback);
  if (!(v >= 0)) throw Error(c.where(key) + ": must be >= 0");
  return v;
}

double fraction(const Config& c, const std::string& key, double fallback) {
  const double v = c.number(key, fallback);
  if (!(v >= 0 && v <= 1)) throw Error(c.where(key) + ": must be in [0, 1]");
  return v;
}

// A scenario's `hand` section: the tendons of the underactuated hand.
sim::HandSettings readHand(const Config& c, sim::HandSettings h) {
  c.allowOnly({"max_tension", "tendon_speed", "tendon_stiffness", "spring"});
  h.max_tension = c.number("max_tension", h.max_tension);
  h.tendon_speed = c.number("tendon_speed", h.tendon_speed);
  h.tendon_stiffness = c.number("tendon_stiffness", h.tendon_stiffness);
  h.spring = c.number("spring", h.spring);
  return h;
}

// The scenario's `name`, by default its file name without the extension.
std::string scenarioName(const Config& c) {
  return c.text("name", fs::path(c.origin()).stem().string());
}

}  // namespace

sim::WorldSettings readPhysics(const Config& c, sim::WorldSettings s) {
  c.allowOnly({"time_step",
               "substeps",
               "solver_iterations",
               "solver_residual",
               "contact_erp",
               "friction_erp",
               "global_cfm",
               "linear_slop",
               "warm_start",
               "articulated_warm_start",
               "friction_warm_start",
               "torsional_warm_start",
               "split_impulse",
               "friction_anchors",
               "multipoint_iterations",
               "collision_margin",
               "damping_rest_speed",
               "response_reuse_tolerance",
               "max_linear_speed",
               "max_angular_speed",
               "max_penetration",
               "gravity"});
  s.gravity = c.vector3("gravity", s.gravity);
  s.time_step = c.number("time_step", s.time_step);
  s.substeps = c.integer("substeps", s.substeps);
  s.solver_iterations = c.integer("solver_iterations", s.solver_iterations);
  s.solver_residual = nonNegative(c, "solver_residual", s.solver_residual);
  s.contact_erp = c.number("contact_erp", s.contact_erp);
  s.friction_erp = c.number("friction_erp", s.friction_erp);
  s.global_cfm = c.number("global_cfm", s.global_cfm);
  s.linear_slop = c.number("linear_slop", s.linear_slop);
  s.warm_start = c.number("warm_start", s.warm_start);
  s.articulated_warm_start = fraction(c, "articulated_warm_start", s.articulated_warm_start);
  s.friction_warm_start = fraction(c, "friction_warm_start", s.friction_warm_start);
  s.torsional_warm_start = fraction(c, "torsional_warm_start", s.torsional_warm_start);
  s.split_impulse = c.flag("split_impulse", s.split_impulse);
  s.friction_anchors = c.flag("friction_anchors", s.friction_anchors);
  s.multipoint_iterations = c.integer("multipoint_iterations", s.multipoint_iterations);
  s.collision_margin = c.number("collision_margin", s.collision_margin);
  s.damping_rest_speed = nonNegative(c, "damping_rest_speed", s.damping_rest_speed);
  s.response_reuse_tolerance =
      nonNegative(c, "response_reuse_tolerance", s.response_reuse_tolerance);
  s.max_linear_speed = c.number("max_linear_speed", s.max_linear_speed);
  s.max_angular_speed = c.number("max_angular_speed", s.max_angular_speed);
  s.max_penetration = c.number("max_penetration", s.max_penetration);
  if (!(s.time_step > 0 && s.time_step <= 0.1))
    throw Error(c.where("time_step") + ": must be in (0, 0.1] s");
  if (s.substeps < 1) throw Error(c.where("substeps") + ": must be at least 1");
  if (s.solver_iterations < 1) throw Error(c.where("solver_iterations") + ": must be at least 1");
  return s;
}

JudgeSettings readJudge(const Config& c) {
  c.allowOnly({"hold_time", "margin", "slip_tolerance", "contact_grace"});
  JudgeSettings j;
  j.hold_time = c.number("hold_time", j.hold_time);
  j.margin = c.number("margin", j.margin);
  j.slip_tolerance = c.number("slip_tolerance", j.slip_tolerance);
  j.contact_grace = c.number("contact_grace", j.contact_grace);
  if (!(j.hold_time > 0)) throw Error(c.where("hold_time") + ": must be positive");
  return j;
}

Eigen::Matrix3d frameFromAxes(const Eigen::Vector3d& a, int primary, const Eigen::Vector3d& b,
                              int secondary, const std::string& what) {
  if (a.norm() < 1e-9) throw Error(what + ": the approach direction is zero");
  const Eigen::Vector3d p = a.normalized();
  const Eigen::Vector3d q0 = b - b.dot(p) * p;
  if (q0.norm() < 1e-6) throw Error(what + ": the two directions are parallel");
  const Eigen::Vector3d q = q0.normalized();
  Eigen::Matrix3d r;
  r.col(primary) = p;
  r.col(secondary) = q;
  const int third = 3 - primary - secondary;
  // Right-handed: col(third) follows from the cyclic order of the other two.
  r.col(third) = ((primary + 1) % 3 == secondary) ? p.cross(q) : q.cross(p);
  return r;
}

HoldScenario parseHoldScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_position", "object_yaw", "object_friction", "contacts",
               "effector", "grasp", "table", "motion", "physics", "judge", "hand", "camera"});
  HoldScenario s;
  s.name = scenarioName(c);
  s.effector = parseEffector(c.text("effector"));

  const std::string object = c.text("object");
  const fs::path as_path = fs::path(c.origin()).parent_path() / object;
  s.object_urdf = object.size() > 5 && object.substr(object.size() - 5) == ".urdf"
                      ? as_path.lexically_normal().string()
                      : objectUrdfPath(project_root, object);
  if (!fs::exists(s.object_urdf)) throw Error(c.where("object") + ": no URDF at " + s.object_urdf);

  const Config table = c.section("table");
  table.allowOnly({"height", "center", "size", "friction"});
  s.table_height = table.number("height", s.table_height);
  if (table.has("center")) {
    const auto v = table.numbers("center", 2);
    s.table_center = {v[0], v[1]};
  }
  s.table_size = table.vector3("size", s.table_size);
  s.table_friction = table.number("friction", s.table_friction);

  const auto xy = c.numbers("object_position", 2);
  s.object_pose = Pose::Identity();
  s.object_pose.translate(Eigen::Vector3d(xy[0], xy[1], s.table_height + 0.001));
  s.object_pose.rotate(Eigen::AngleAxisd(c.number("object_yaw", 0.0), Eigen::Vector3d::UnitZ()));
  s.object_friction = c.number("object_friction", -1.0);

  // contacts: {"effector/LINK" or "object/LINK": {lateral, rolling, spinning}}; a bare body name
  // is its root link. Unknown links are reported when the scene is built.
  const Config contacts = c.section("contacts");
  for (const std::string& key : contacts.keys()) {
    const std::size_t slash = key.find('/');
    const std::string body = key.substr(0, slash);
    if (body != "object" && body != "effector")
      throw Error(contacts.where(key) + ": expected object/LINK or effector/LINK");
    const Config entry = contacts.section(key);
    entry.allowOnly({"lateral", "rolling", "spinning"});
    sim::LinkContact lc;
    lc.lateral = entry.number("lateral", -1);
    lc.rolling = entry.number("rolling", -1);
    lc.spinning = entry.number("spinning", -1);
    std::string link = slash == std::string::npos ? "" : key.substr(slash + 1);
    s.contacts[body][link] = lc;
  }

  const Config grasp = c.section("grasp");
  grasp.allowOnly({"position", "approach", "axis"});
  s.grasp = Pose::Identity();
  s.grasp.translate(grasp.vector3("position"));
  // Gripper TCP: x = approach, y = closing. Hand TCP: y = approach, x = along the fingers.
  const bool gripper = s.effector == Effector::kGripper;
  s.grasp.rotate(frameFromAxes(grasp.vector3("approach"), gripper ? 0 : 1, grasp.vector3("axis"),
                               gripper ? 1 : 0, grasp.where("axis")));

  const Config motion = c.section("motion");
  motion.allowOnly({"pregrasp", "approach_speed", "opening", "close_time", "lift", "lift_speed"});
  s.pregrasp = motion.number("pregrasp", gripper ? 0.15 : 0.10);
  s.approach_speed = motion.number("approach_speed", s.approach_speed);
  s.gripper_opening = motion.number("opening", s.gripper_opening);
  s.close_time = motion.number("close_time", s.close_time);
  s.lift = motion.number("lift", s.lift);
  s.lift_speed = motion.number("lift_speed", s.lift_speed);
  if (s.approach_speed <= 0 || s.lift_speed <= 0)
    throw Error(motion.where("approach_speed") + ": speeds must be positive");

  // The hand's 10-20 g phalanges need a finer step than the gripper (PHYSICS.md).
  sim::WorldSettings physics;
  if (!gripper) physics.time_step = 1.0 / 1000;
  s.physics = readPhysics(c.section("physics"), physics);

  s.judge = readJudge(c.section("judge"));

  s.hand = readHand(c.section("hand"), s.hand);
  return s;
}

HoldScenario loadHoldScenario(const std::string& path, const std::string& project_root) {
  return parseHoldScenario(Config::load(path), project_root);
}

namespace {

// The scenario's `table`, where only its height may be set (the robot's scenes).
double robotTableHeight(const Config& c, double fallback) {
  const Config table = c.section("table");
  table.allowOnly({"height"});
  return table.number("height", fallback);
}

// The scenario's `object`, an id under project_root/objects/ whose URDF must exist.
std::string objectId(const Config& c, const std::string& project_root) {
  const std::string id = c.text("object");
  const std::string urdf = objectUrdfPath(project_root, id);
  if (!fs::exists(urdf)) throw Error(c.where("object") + ": no URDF at " + urdf);
  return id;
}

}  // namespace

bool isRobotHoldScenario(const Config& c) { return c.text("effector", "") == "robot_gripper"; }

RobotHoldScenario parseRobotHoldScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_friction", "effector", "grasp_height", "table", "motion",
               "physics", "judge"});
  RobotHoldScenario s;
  s.name = scenarioName(c);
  s.object_id = objectId(c, project_root);
  s.object_friction = c.number("object_friction", -1.0);
  s.grasp_height = c.number("grasp_height", s.grasp_height);
  s.table_height = robotTableHeight(c, s.table_height);
  const Config motion = c.section("motion");
  motion.allowOnly({"close_time", "lift", "lift_speed"});
  s.close_time = motion.number("close_time", s.close_time);
  s.lift = motion.number("lift", s.lift);
  s.lift_speed = motion.number("lift_speed", s.lift_speed);
  if (!(s.lift_speed > 0)) throw Error(motion.where("lift_speed") + ": must be positive");
  s.physics = readPhysics(c.section("physics"));
  s.judge = readJudge(c.section("judge"));
  return s;
}

SceneCamera readSceneCamera(const Config& c) {
  c.allowOnly(
      {"width", "height", "fov_deg", "fx", "fy", "cx", "cy", "near", "far", "position", "look_at"});
  SceneCamera cam;
  render::CameraIntrinsics& k = cam.intrinsics;
  const int width = c.integer("width", k.width), height = c.integer("height", k.height);
  const double near = c.number("near", k.near), far = c.number("far", k.far);
  try {
    if (c.has("fx")) {
      k.width = width;
      k.height = height;
      k.fx = c.number("fx");
      k.fy = c.number("fy", k.fx);
      k.cx = c.number("cx", 0.5 * width);
      k.cy = c.number("cy", 0.5 * height);
      k.near = near;
      k.far = far;
      k.check();
    } else {
      k = render::CameraIntrinsics::fromFieldOfView(
          width, height, c.number("fov_deg", 63.0) * M_PI / 180.0, near, far);
    }
  } catch (const Error& e) {
    throw Error(c.where(c.has("fx") ? "fx" : "width") + ": " + e.what());
  }
  if (c.has("position") != c.has("look_at"))
    throw Error(c.where(c.has("position") ? "position" : "look_at") +
                ": a free camera needs both position and look_at");
  if (c.has("position")) {
    cam.position = c.vector3("position");
    cam.look_at = c.vector3("look_at");
  }
  return cam;
}

bool isRobotViewScenario(const Config& c) { return c.text("effector", "") == "robot_view"; }

RobotViewScenario parseRobotViewScenario(const Config& c, const std::string& project_root) {
  c.allowOnly({"name", "object", "object_position", "object_yaw", "effector", "table", "joints",
               "settle_time", "camera"});
  RobotViewScenario s;
  s.name = scenarioName(c);
  s.object_id = objectId(c, project_root);
  if (c.has("object_position")) {
    const auto xy = c.numbers("object_position", 2);
    s.object_position = {xy[0], xy[1]};
  }
  s.object_yaw = c.number("object_yaw", s.object_yaw);
  s.table_height = robotTableHeight(c, s.table_height);
  const Config joints = c.section("joints");
  for (const std::string& name : joints.keys()) s.joints[name] = joints.number(name);
  s.settle_time = nonNegative(c, "settle_time", s.settle_time);
  return s;
}

nlohmann::json toJson(const HoldRecord& r) {
  return {{"held", r.held},
          {"reason", r.reason},
          {"detail", r.detail},
          {"held_for_s", r.held_for},
          {"slip_m", r.slip},
          {"mean_contacts", r.mean_contacts},
          {"grip_force_n", r.grip_force},
          {"commanded_force_n", r.commanded_force},
          {"lift_height_m", r.lift_height},
          {"sim_time_s", r.sim_time},
          {"wall_time_s", r.wall_time},
          {"solver_iterations", r.solver_iterations}};
}

namespace {

ApproachAxis parseApproachAxis(const Config& c, const std::string& key) {
  const std::string along = c.text(key);
  if (along == "ray") return ApproachAxis::kRay;
  if (along == "axis") return ApproachAxis::kOpticalAxis;
  if (along == "normal") return ApproachAxis::kSurfaceNormal;
  if (along == "side") return ApproachAxis::kSide;
  throw Error(c.where(key) + ": '" + along +
              "' is not an approach (use ray, axis, normal or side)");
}

ArmGraspSettings readArmGrasp(const Config& c, ArmGraspSettings g) {
  c.allowOnly({"pregrasp", "min_pregrasp", "descent", "pad_reach", "clearance", "approach",
               "opening_margin", "side_clearance", "low_pitch", "low_clearance", "palm_shift"});
  g.pregrasp = c.number("pregrasp", g.pregrasp);
  g.min_pregrasp = c.number("min_pregrasp", g.min_pregrasp);
  g.placement.descent = c.number("descent", g.placement.descent);
  g.placement.pad_reach = c.number("pad_reach", g.placement.pad_reach);
  g.placement.plane_clearance = c.number("clearance", g.placement.plane_clearance);
  if (c.has("approach")) g.aim.approach = parseApproachAxis(c, "approach");
  g.aim.opening_margin = c.number("opening_margin", g.aim.opening_margin);
  g.aim.side_clearance = c.number("side_clearance", g.aim.side_clearance);
  g.aim.low_pitch = c.number("low_pitch", g.aim.low_pitch);
  g.aim.low_clearance = c.number("low_clearance", g.aim.low_clearance);
  g.palm_shift = c.number("palm_shift", g.palm_shift);
  if (!(g.pregrasp > 0) || !(g.min_pregrasp > 0))
    throw Error(c.where("pregrasp") + ": pre-grasp distances must be positive");
  if (!(g.aim.opening_margin >= 0))
    throw Error(c.where("opening_margin") + ": must not be negative");
  if (!(g.aim.low_pitch >= 0 && g.aim.low_pitch < 1.5))
    throw Error(c.where("low_pitch") + ": must be in [0, 1.5) rad (0 keeps the wrap level)");
  return g;
}

}  // namespace

RobotExperiment loadRobotExperiment(const std::string& path, const std::string& project_root) {
  const Config c = Config::load(path);
  c.allowOnly({"name", "objects", "arms", "trials", "seed", "model", "placement", "table",
               "object_friction", "settle_time", "approach", "grasp", "motion", "planning",
               "physics", "hand", "judge", "paper"});
  RobotExperiment e;
  e.name = scenarioName(c);
  e.objects = c.texts("objects");
  if (e.objects.empty()) throw Error(c.where("objects") + ": needs at least one object");
  for (const std::string& id : e.objects)
    if (!fs::exists(objectUrdfPath(project_root, id)))
      throw Error(c.where("objects") + ": no URDF at " + objectUrdfPath(project_root, id));
  if (c.has("arms")) {
    e.arms.clear();
    for (const std::string& a : c.texts("arms")) {
      try {
        e.arms.push_back(parseArm(a));
      } catch (const Error& err) {
        throw Error(c.where("arms") + ": " + err.what());
      }
    }
  }
  e.trials = c.integer("trials", e.trials);
  if (e.trials < 1) throw Error(c.where("trials") + ": must be at least 1");
  e.seed = std::uint64_t(c.integer("seed", 1));
  if (c.has("model")) {
    const fs::path m = c.text("model");
    e.model = (m.is_absolute() ? m : fs::path(path).parent_path() / m).string();
  }

  RobotTrialScenario base;
  const Config placement = c.section("placement");
  placement.allowOnly({"position", "toward_arm", "noise", "yaw"});
  if (placement.has("position")) {
    const auto xy = placement.numbers("position", 2);
    base.object_position = {xy[0], xy[1]};
  }
  // m sideways towards the executing arm: the left arm's trials put the object at +y, the
  // right's at -y.
  const double toward_arm = placement.number("toward_arm", 0.0);
  if (!(std::abs(toward_arm) <= 0.4))
    throw Error(placement.where("toward_arm") + ": must be within 0.4 m (the table's half width)");
  base.position_noise = placement.number("noise", base.position_noise);
  if (base.position_noise < 0) throw Error(placement.where("noise") + ": must not be negative");
  if (placement.has("yaw") && placement.text("yaw") != "random") {
    base.random_yaw = false;
    base.object_yaw = placement.number("yaw");
  }
  base.table_height = robotTableHeight(c, base.table_height);
  base.object_friction = c.number("object_friction", -1.0);
  base.settle_time = c.number("settle_time", base.settle_time);
  const Config approach = c.section("approach");
  approach.allowOnly({"along", "speed"});
  // The arms' approach, unless an arm's grasp section names its own.
  if (approach.has("along")) {
    const ApproachAxis along = parseApproachAxis(approach, "along");
    for (auto& [arm, g] : base.grasp) g.aim.approach = along;
  }
  base.approach_speed = approach.number("speed", base.approach_speed);
  const Config grasp = c.section("grasp");
  grasp.allowOnly({"left", "right"});
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    base.grasp[arm] = readArmGrasp(grasp.section(toString(arm)), base.grasp[arm]);
  const Config motion = c.section("motion");
  motion.allowOnly({"close_time", "lift", "lift_speed", "speed_fraction"});
  base.close_time = motion.number("close_time", base.close_time);
  base.lift = motion.number("lift", base.lift);
  base.lift_speed = motion.number("lift_speed", base.lift_speed);
  base.speed_fraction = motion.number("speed_fraction", base.speed_fraction);
  if (!(base.approach_speed > 0) || !(base.lift_speed > 0))
    throw Error(c.where("motion") + ": approach and lift speeds must be positive");
  if (!(base.speed_fraction > 0 && base.speed_fraction <= 1))
    throw Error(motion.where("speed_fraction") + ": must be in (0, 1]");
  const Config planning = c.section("planning");
  planning.allowOnly({"planner", "time_limit", "resolution", "simplify", "margin"});
  base.planning.planner = planning.text("planner", base.planning.planner);
  base.planning.time_limit = planning.number("time_limit", base.planning.time_limit);
  base.planning.resolution = planning.number("resolution", base.planning.resolution);
  base.planning.simplify = planning.flag("simplify", base.planning.simplify);
  base.collision.margin = planning.number("margin", base.collision.margin);
  if (!(base.planning.time_limit > 0) || !(base.planning.resolution > 0))
    throw Error(c.where("planning") + ": time_limit and resolution must be positive");
  base.hand = readHand(c.section("hand"), base.hand);
  base.judge = readJudge(c.section("judge"));
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    RobotTrialScenario s = base;
    s.name = e.name;
    s.arm = arm;
    s.object_position.y() += arm == Arm::kLeft ? toward_arm : -toward_arm;
    // The hand's 10-20 g phalanges need a finer step than the gripper (PHYSICS.md).
    sim::WorldSettings physics;
    if (arm == Arm::kRight) physics.time_step = 1.0 / 1000;
    s.physics = readPhysics(c.section("physics"), physics);
    e.scenarios[arm] = s;
  }

  const Config paper = c.section("paper");
  paper.allowOnly({"trials", "left", "right"});
  e.paper_trials = paper.integer("trials", 0);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    if (!paper.has(toString(arm))) continue;
    for (double v : paper.numbers(toString(arm), e.objects.size())) e.paper[arm].push_back(int(v));
  }
  return e;
}

nlohmann::json toJson(const RobotTrialRecord& r) {
  using nlohmann::json;
  json candidates = json::array();
  for (const BinCandidate& c : r.candidates) {
    json arms = json::object();
    for (const auto& [arm, f] : c.arms)
      arms[toString(arm)] = {
          {"feasible", f.feasible}, {"why_not", f.why_not}, {"plan_s", f.plan_seconds}};
    json jc = {{"bin", c.bin},
               {"pixel", {c.rect.center.row, c.rect.center.col}},
               {"angle_rad", c.rect.angle},
               {"width_px", c.rect.opening},
               {"score", c.score},
               {"placed", c.placed},
               {"arms", arms}};
    if (c.placed) {
      const Eigen::Vector3d t = c.tcp.translation(), a = c.tcp.rotation().col(0),
                            cl = c.tcp.rotation().col(1);
      jc["grasp_m"] = {t.x(), t.y(), t.z()};
      jc["approach"] = {a.x(), a.y(), a.z()};
      jc["closing"] = {cl.x(), cl.y(), cl.z()};
      jc["opening_m"] = c.opening;
    }
    candidates.push_back(jc);
  }
  const Eigen::Vector3d p = r.object_position;
  json j = {{"scenario", r.scenario},
            {"object", r.object},
            {"arm", toString(r.arm)},
            {"effector", effectorOf(r.arm)},
            {"trial", r.trial},
            {"seed", r.seed},
            {"object_position_m", {p.x(), p.y(), p.z()}},
            {"object_yaw_rad", r.object_yaw},
            {"candidates", candidates},
            {"executed_bin", r.executed_bin},
            {"success", r.success},
            {"reason", r.reason},
            {"detail", r.detail},
            {"grip_force_n", r.hold.grip_force},
            {"times_s",
             {{"settle", r.settle_seconds},
              {"render", r.render_seconds},
              {"propose", r.propose_seconds},
              {"plan", r.plan_seconds},
              {"execute", r.execute_seconds},
              {"wall", r.wall_seconds},
              {"sim", r.sim_seconds}}}};
  if (!r.hold.reason.empty()) j["hold"] = toJson(r.hold);
  return j;
}

TrialResult trialResultFromJson(const nlohmann::json& j) {
  TrialResult t;
  t.object = j.at("object").get<std::string>();
  t.arm = parseArm(j.at("arm").get<std::string>());
  t.trial = j.at("trial").get<int>();
  t.seed = j.at("seed").get<std::uint64_t>();
  t.success = j.at("success").get<bool>();
  t.reason = j.at("reason").get<std::string>();
  const nlohmann::json& s = j.at("times_s");
  t.settle_seconds = s.at("settle");
  t.render_seconds = s.at("render");
  t.propose_seconds = s.at("propose");
  t.plan_seconds = s.at("plan");
  t.execute_seconds = s.at("execute");
  t.wall_seconds = s.at("wall");
  t.sim_seconds = s.at("sim");
  return t;
}

}  // namespace orangesim::experiment
