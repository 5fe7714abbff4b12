#include "scenario/experiment_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "core/error.h"
#include "plan/planner.h"
#include "scenario/detail_fields.h"
#include "scenario/readers.h"
#include "scene/robot_scene.h"

namespace orangesim::scenario {
namespace {

namespace fs = std::filesystem;
using namespace internal;
using scene::Effector;
using trial::ApproachAxis;
using trial::ArmGraspSettings;
using trial::RobotTrialScenario;

ApproachAxis parseApproachAxis(const Config& c, const std::string& key) {
  const std::string along = c.text(key);
  if (const std::optional<ApproachAxis> a = trial::approachAxisNamed(along)) return *a;
  throw Error(c.where(key) + ": '" + along +
              "' is not an approach (use ray, axis, normal, side, vertical or level)");
}

ArmGraspSettings readArmGrasp(const Config& c, ArmGraspSettings g) {
  c.allowOnly({"pregrasp", "min_pregrasp", "descent", "pad_reach", "clearance", "approach",
               "opening_margin", "side_clearance", "side_height", "side_centring", "low_pitch",
               "low_clearance", "low_from_above", "palm_shift", "thumb_shift",
               "min_centre_height"});
  g.pregrasp = inRange(c, "pregrasp", g.pregrasp, 0.001, 0.5, "m");
  g.min_pregrasp = inRange(c, "min_pregrasp", g.min_pregrasp, 0.001, 0.5, "m");
  g.placement.descent = inRange(c, "descent", g.placement.descent, 0, 0.2, "m");
  g.placement.pad_reach = inRange(c, "pad_reach", g.placement.pad_reach, 0, 0.2, "m");
  g.placement.plane_clearance = inRange(c, "clearance", g.placement.plane_clearance, 0, 0.1, "m");
  if (c.has("approach")) g.aim.approach = parseApproachAxis(c, "approach");
  g.aim.opening_margin = inRange(c, "opening_margin", g.aim.opening_margin, 0, 0.1, "m");
  g.aim.side_clearance = inRange(c, "side_clearance", g.aim.side_clearance, 0, 0.2, "m");
  g.aim.side_height = inRange(c, "side_height", g.aim.side_height, 0, 1, "(of the height)");
  g.aim.side_centring = c.flag("side_centring", g.aim.side_centring);
  g.aim.low_pitch = c.number("low_pitch", g.aim.low_pitch);
  g.aim.low_clearance = inRange(c, "low_clearance", g.aim.low_clearance, 0, 0.2, "m");
  g.aim.low_from_above = c.flag("low_from_above", g.aim.low_from_above);
  g.palm_shift = inRange(c, "palm_shift", g.palm_shift, -0.2, 0.2, "m");
  g.thumb_shift = inRange(c, "thumb_shift", g.thumb_shift, -0.2, 0.2, "m");
  g.min_centre_height = c.number("min_centre_height", g.min_centre_height);
  if (!(g.min_centre_height >= 0 && g.min_centre_height < 1))
    throw Error(c.where("min_centre_height") + ": must be 0 (off) or a height in metres");
  if (!(g.aim.low_pitch >= 0 && g.aim.low_pitch < 1.5))
    throw Error(c.where("low_pitch") + ": must be in [0, 1.5) rad (0 keeps the wrap level)");
  return g;
}

// name, objects, arms, trials, seed and model.
// seed: a whole number from 0 to 2^62 (as --seed), read from its digits (a double would round
// seeds above 2^53).
std::uint64_t readSeed(const Config& c) {
  if (!c.has("seed")) return 1;
  const std::string t = c.text("seed");
  const std::string range = ": must be a whole number from 0 to 4611686018427387904";
  if (t.empty() || t.size() > 19 || t.find_first_not_of("0123456789") != std::string::npos)
    throw Error(c.where("seed") + range + " (got '" + t + "')");
  const std::uint64_t v = std::stoull(t);
  if (v > 4611686018427387904ull) throw Error(c.where("seed") + range);
  return v;
}

void readPlan(const Config& c, const std::string& path, const std::string& project_root,
              RobotExperiment& e) {
  e.name = scenarioName(c);
  e.objects = c.texts("objects");
  if (e.objects.empty()) throw Error(c.where("objects") + ": needs at least one object");
  for (const std::string& id : e.objects)
    if (!fileExists(scene::objectUrdfPath(project_root, id)))
      throw Error(c.where("objects") + ": no URDF at " + scene::objectUrdfPath(project_root, id));
  for (std::size_t i = 0; i < e.objects.size(); ++i)
    if (std::count(e.objects.begin(), e.objects.end(), e.objects[i]) > 1)
      throw Error(c.where("objects") + ": '" + e.objects[i] + "' is there twice");
  if (c.has("arms")) {
    e.arms.clear();
    for (const std::string& a : c.texts("arms")) {
      try {
        e.arms.push_back(scene::parseArm(a));
      } catch (const Error& err) {
        throw Error(c.where("arms") + ": " + err.what());
      }
      if (std::count(e.arms.begin(), e.arms.end(), e.arms.back()) > 1)
        throw Error(c.where("arms") + ": the " + a + " arm is there twice");
    }
    if (e.arms.empty()) throw Error(c.where("arms") + ": needs at least one arm");
  }
  e.trials = wholeInRange(c, "trials", e.trials, 1, 100000, "trials per object and arm");
  e.seed = readSeed(c);
  if (c.has("model")) {
    const fs::path m = c.text("model");
    e.model = (m.is_absolute() ? m : fs::path(path).parent_path() / m).string();
    if (!fileExists((fs::path(e.model) / "card.json").string()))
      throw Error(c.where("model") + ": no model folder at " + e.model + " (no card.json there)");
  }
}

// placement {position, toward_arm, noise, yaw}; returns toward_arm (m sideways towards the
// executing arm: the left arm's trials put the object at +y, the right's at -y).
double readPlacement(const Config& c, RobotTrialScenario& base) {
  const Config placement = c.section("placement");
  placement.allowOnly({"position", "toward_arm", "noise", "yaw"});
  if (placement.has("position")) {
    const auto xy = placement.numbers("position", 2);
    base.object_position = {xy[0], xy[1]};
  }
  const double toward_arm = placement.number("toward_arm", 0.0);
  if (!(std::abs(toward_arm) <= 0.4))
    throw Error(placement.where("toward_arm") + ": must be within 0.4 m (the table's half width)");
  base.position_noise = inRange(placement, "noise", base.position_noise, 0, 0.1, "m");
  if (placement.has("yaw") && placement.text("yaw") != "random") {
    base.random_yaw = false;
    base.object_yaw = inRange(placement, "yaw", 0, -10, 10, "rad (or random)");
  }
  return toward_arm;
}

// approach {along, speed} and grasp {left, right}: the arms' approach, unless an arm's grasp
// section names its own.
void readGrasps(const Config& c, RobotTrialScenario& base) {
  const Config approach = c.section("approach");
  approach.allowOnly({"along", "speed"});
  if (approach.has("along")) {
    const ApproachAxis along = parseApproachAxis(approach, "along");
    for (auto& [arm, g] : base.grasp) g.aim.approach = along;
  }
  base.approach_speed = inRange(approach, "speed", base.approach_speed, 0.001, 1, "m/s");
  const Config grasp = c.section("grasp");
  grasp.allowOnly({"left", "right"});
  for (Effector arm : {Effector::kGripper, Effector::kHand})
    base.grasp[arm] = readArmGrasp(grasp.section(scene::armName(arm)), base.grasp[arm]);
}

// motion {close_time, lift, lift_speed, speed_fraction} and planning {planner, time_limit,
// resolution, simplify, margin}.
void readMotionAndPlanning(const Config& c, RobotTrialScenario& base) {
  const Config motion = c.section("motion");
  motion.allowOnly({"close_time", "lift", "lift_speed", "speed_fraction"});
  base.close_time = inRange(motion, "close_time", base.close_time, 0.01, 10, "s");
  base.lift = inRange(motion, "lift", base.lift, 0, 1.0, "m");
  base.lift_speed = inRange(motion, "lift_speed", base.lift_speed, 0.001, 1.0, "m/s");
  base.speed_fraction = motion.number("speed_fraction", base.speed_fraction);
  if (!(base.speed_fraction > 0 && base.speed_fraction <= 1))
    throw Error(motion.where("speed_fraction") + ": must be in (0, 1]");
  const Config planning = c.section("planning");
  planning.allowOnly(
      {"planner", "time_limit", "resolution", "simplify", "margin", "other_arm", "check_all"});
  base.planning.planner = planning.text("planner", base.planning.planner);
  const auto& planners = plan::plannerNames();
  if (std::find(planners.begin(), planners.end(), base.planning.planner) == planners.end())
    throw Error(planning.where("planner") + ": unknown planner '" + base.planning.planner +
                "' (rrtconnect, rrt, kpiece or prm)");
  base.planning.time_limit =
      inRange(planning, "time_limit", base.planning.time_limit, 0.001, 600, "s a plan");
  base.planning.resolution =
      inRange(planning, "resolution", base.planning.resolution, 0.001, 0.5, "rad (or m) a check");
  base.planning.simplify = planning.flag("simplify", base.planning.simplify);
  base.collision.margin = inRange(planning, "margin", base.collision.margin, 0, 0.1, "m");
  base.other_arm = planning.flag("other_arm", base.other_arm);
  base.check_all = planning.flag("check_all", base.check_all);
}

// paper {trials, left, right}: the paper's successes per object.
void readPaper(const Config& c, RobotExperiment& e) {
  const Config paper = c.section("paper");
  paper.allowOnly({"trials", "left", "right"});
  e.paper_trials = paper.integer("trials", 0);
  for (Effector arm : {Effector::kGripper, Effector::kHand}) {
    if (!paper.has(scene::armName(arm))) continue;
    for (double v : paper.numbers(scene::armName(arm), e.objects.size()))
      e.paper[arm].push_back(int(v));
  }
}

// camera {noise, baseline, disparity_sigma, disparity_step, edge_jump, edge_width, dropout}: the
// head camera's sensor model (render/depth_noise.h), on unless noise is false.
std::optional<render::DepthNoise> readCamera(const Config& c) {
  const Config camera = c.section("camera");
  camera.allowOnly({"noise", "baseline", "disparity_sigma", "disparity_step", "edge_jump",
                    "edge_width", "dropout"});
  render::DepthNoise n;
  n.baseline = inRange(camera, "baseline", n.baseline, 0.01, 1, "m");
  n.disparity_sigma = inRange(camera, "disparity_sigma", n.disparity_sigma, 0, 10, "px");
  n.disparity_step = inRange(camera, "disparity_step", n.disparity_step, 0, 1, "px");
  n.edge_jump = inRange(camera, "edge_jump", n.edge_jump, 0, 1, "m");
  n.edge_width = wholeInRange(camera, "edge_width", n.edge_width, 0, 20, "px");
  n.dropout = fraction(camera, "dropout", n.dropout);
  try {
    n.check();
  } catch (const Error& e) {
    throw Error(c.where("camera") + ": " + e.what());
  }
  if (!camera.flag("noise", true)) return std::nullopt;
  return n;
}

// proposals {per_bin, min_distance, border}: which of the model's grasps each bin offers.
void readProposals(const Config& c, RobotExperiment& e) {
  const Config section = c.section("proposals");
  section.allowOnly({"per_bin", "min_distance", "border"});
  grasp::PeakOptions& p = e.proposals;
  p.per_bin = section.integer("per_bin", p.per_bin);
  p.distance = wholeInRange(section, "min_distance", p.distance, 0, 1000, "px");
  p.border = wholeInRange(section, "border", p.border, 0, 1000, "px");
  if (p.per_bin < 1 || p.per_bin > 50)
    throw Error(section.where("per_bin") + ": must be 1 to 50 grasps a bin");
}

// The experiment file's top-level keys.
const std::vector<std::string> kExperimentKeys = {"name",
                                                  "objects",
                                                  "arms",
                                                  "trials",
                                                  "seed",
                                                  "model",
                                                  "placement",
                                                  "table",
                                                  "object_friction",
                                                  "object_properties",
                                                  "settle_time",
                                                  "approach",
                                                  "grasp",
                                                  "motion",
                                                  "planning",
                                                  "physics",
                                                  "hand",
                                                  "judge",
                                                  "proposals",
                                                  "camera",
                                                  "paper",
                                                  "effector_friction",
                                                  "gripper_force",
                                                  "morphology",
                                                  "expect"};

}  // namespace

RobotExperiment loadRobotExperiment(const std::string& path, const std::string& project_root,
                                    const std::vector<ConfigOverride>& overrides) {
  const Config c = Config::load(path).withOverrides(overrides);
  c.allowOnly(kExperimentKeys);
  RobotExperiment e;
  readPlan(c, path, project_root, e);
  RobotTrialScenario base;
  const double toward_arm = readPlacement(c, base);
  base.table_height = robotTableHeight(c, base.table_height);
  const ObjectAndEffector keys = readObjectAndEffector(c);
  applyObjectAndEffector(keys, base);
  e.morphology = keys.morphology;
  base.settle_time = inRange(c, "settle_time", base.settle_time, 0, 30, "s");
  base.camera_noise = readCamera(c);
  readGrasps(c, base);
  readMotionAndPlanning(c, base);
  base.hand = readHand(c.section("hand"), base.hand);
  base.judge = readJudge(c.section("judge"));
  e.expect = readExpectations(c.section("expect"));
  for (Effector arm : {Effector::kGripper, Effector::kHand}) {
    RobotTrialScenario s = base;
    s.name = e.name;
    s.arm = arm;
    s.object_position.y() += arm == Effector::kGripper ? toward_arm : -toward_arm;
    // The hand's 10-20 g phalanges need a finer step than the gripper (PHYSICS.md).
    sim::WorldSettings physics;
    if (arm == Effector::kHand) physics.time_step = 1.0 / 1000;
    // Both arms' settings, then those under the arm's own name.
    const Config both = c.section("physics");
    physics = readPhysics(both, physics, {"left", "right"});
    s.physics = readPhysics(both.section(scene::armName(arm)), physics);
    e.scenarios[arm] = s;
  }
  readProposals(c, e);
  readPaper(c, e);
  return e;
}

}  // namespace orangesim::scenario
