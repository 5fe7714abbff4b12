#include "scenario/readers.h"

#include "core/error.h"
#include "core/units.h"
#include "scenario/detail_fields.h"

namespace orangesim::scenario {

using internal::fraction;
using internal::inRange;
using internal::nonNegative;
using internal::wholeInRange;

sim::WorldSettings readPhysics(const Config& c, sim::WorldSettings s,
                               const std::vector<std::string>& sections) {
  std::vector<std::string> keys{"time_step",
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
                                "gravity"};
  keys.insert(keys.end(), sections.begin(), sections.end());
  c.allowOnly(keys);
  s.gravity = c.vector3("gravity", s.gravity);
  s.time_step = inRange(c, "time_step", s.time_step, 1e-5, 0.1, "s");
  s.substeps = wholeInRange(c, "substeps", s.substeps, 1, 100, "Bullet steps a time step");
  s.solver_iterations =
      wholeInRange(c, "solver_iterations", s.solver_iterations, 1, 1000, "iterations a step");
  s.solver_residual = inRange(c, "solver_residual", s.solver_residual, 0, 1, "");
  s.contact_erp = fraction(c, "contact_erp", s.contact_erp);
  s.friction_erp = fraction(c, "friction_erp", s.friction_erp);
  s.global_cfm = fraction(c, "global_cfm", s.global_cfm);
  s.linear_slop = inRange(c, "linear_slop", s.linear_slop, 0, 0.01, "m");
  s.warm_start = fraction(c, "warm_start", s.warm_start);
  s.articulated_warm_start = fraction(c, "articulated_warm_start", s.articulated_warm_start);
  s.friction_warm_start = fraction(c, "friction_warm_start", s.friction_warm_start);
  s.torsional_warm_start = fraction(c, "torsional_warm_start", s.torsional_warm_start);
  s.split_impulse = c.flag("split_impulse", s.split_impulse);
  s.friction_anchors = c.flag("friction_anchors", s.friction_anchors);
  s.multipoint_iterations =
      wholeInRange(c, "multipoint_iterations", s.multipoint_iterations, 0, 20, "iterations");
  s.collision_margin = inRange(c, "collision_margin", s.collision_margin, 0, 0.05, "m");
  s.damping_rest_speed = inRange(c, "damping_rest_speed", s.damping_rest_speed, 0, 1, "m/s");
  s.response_reuse_tolerance =
      inRange(c, "response_reuse_tolerance", s.response_reuse_tolerance, 0, 0.01, "rad or m");
  s.max_linear_speed = inRange(c, "max_linear_speed", s.max_linear_speed, 0.01, 1000, "m/s");
  s.max_angular_speed = inRange(c, "max_angular_speed", s.max_angular_speed, 0.01, 10000, "rad/s");
  s.max_penetration = inRange(c, "max_penetration", s.max_penetration, 1e-4, 1, "m");
  return s;
}

namespace {

// judge.disturbance: {enabled, shake_amplitude, shake_angle, shake_frequency, shake_cycles,
// pull_rate, pull_max}.
trial::DisturbanceSettings readDisturbance(const Config& c) {
  c.allowOnly({"enabled", "shake_amplitude", "shake_angle", "shake_frequency", "shake_cycles",
               "pull_rate", "pull_max"});
  trial::DisturbanceSettings d;
  d.enabled = c.flag("enabled", !c.keys().empty());
  d.shake_amplitude = inRange(c, "shake_amplitude", d.shake_amplitude, 0, 0.2, "m");
  d.shake_angle = inRange(c, "shake_angle", d.shake_angle, 0, 1.5, "rad");
  d.shake_frequency = inRange(c, "shake_frequency", d.shake_frequency, 0.1, 50, "Hz");
  d.shake_cycles = wholeInRange(c, "shake_cycles", d.shake_cycles, 0, 50, "cycles an axis");
  d.pull_rate = inRange(c, "pull_rate", d.pull_rate, 0.01, 1000, "N/s");
  d.pull_max = inRange(c, "pull_max", d.pull_max, 0.01, 1000, "N");
  internal::checkPhaseTime(c, "shake_cycles", 6 * d.shake_cycles / d.shake_frequency,
                           "the shakes (6 axes of shake_cycles / shake_frequency)");
  internal::checkPhaseTime(c, "pull_rate", d.pull_max / d.pull_rate,
                           "the pull (pull_max / pull_rate)");
  return d;
}

}  // namespace

ObjectProperties readObjectProperties(const Config& c) {
  c.allowOnly({"rolling_friction", "spinning_friction", "mass", "mass_scale", "scale"});
  ObjectProperties out;
  out.scale = c.number("scale", 1.0);
  if (!(out.scale >= 0.2 && out.scale <= 5.0))
    throw Error(c.where("scale") + ": must lie in [0.2, 5]");
  sim::BodyProperties& p = out.body;
  // Unset (-1): the URDF's values.
  if (c.has("rolling_friction")) p.rolling_friction = inRange(c, "rolling_friction", 0, 0, 1, "m");
  if (c.has("spinning_friction"))
    p.spinning_friction = inRange(c, "spinning_friction", 0, 0, 1, "m");
  p.mass = c.has("mass") ? inRange(c, "mass", 0, 0.001, 100, "kg") : p.mass;
  p.mass_scale = c.has("mass_scale") ? inRange(c, "mass_scale", 0, 0.01, 100, "") : p.mass_scale;
  if (c.has("mass") && c.has("mass_scale"))
    throw Error(c.where("mass_scale") + ": give the mass or its scale, not both");
  return out;
}

ObjectAndEffector readObjectAndEffector(const Config& c) {
  ObjectAndEffector r;
  if (c.has("object_friction"))
    r.object_friction = inRange(c, "object_friction", 0, 0, 10, "(friction coefficient)");
  r.object = readObjectProperties(c.section("object_properties"));
  r.morphology = readMorphology(c.section("morphology"));
  // -1: the URDF's friction and the gripper's own force limit.
  if (c.has("effector_friction"))
    r.effector_friction = inRange(c, "effector_friction", 0, 0, 10, "(friction coefficient)");
  if (c.has("gripper_force"))
    r.gripper_force = inRange(c, "gripper_force", 0, 0.1, 1000, "N per finger");
  return r;
}

scene::Morphology readMorphology(const Config& c) {
  c.allowOnly({"gripper", "hand"});
  scene::Morphology m;
  const Config g = c.section("gripper");
  g.allowOnly({"pad_width", "pad_length", "stroke"});
  const std::pair<const char*, std::optional<double>*> gripper[] = {
      {"pad_width", &m.gripper.pad_width},
      {"pad_length", &m.gripper.pad_length},
      {"stroke", &m.gripper.stroke}};
  for (const auto& [key, value] : gripper)
    if (g.has(key)) *value = g.number(key);
  const Config h = c.section("hand");
  h.allowOnly({"phalanx_scale", "fingers", "palm_width"});
  if (h.has("phalanx_scale") && h.node("phalanx_scale").IsMap()) {
    const Config scales = h.section("phalanx_scale");
    scales.allowOnly(scene::handFingers());
    for (const std::string& finger : scales.keys())
      m.hand.phalanx_scale[finger] = scales.number(finger);
  } else if (h.has("phalanx_scale")) {
    for (const std::string& finger : scene::handFingers())
      m.hand.phalanx_scale[finger] = h.number("phalanx_scale");
  }
  m.hand.fingers = h.integer("fingers", m.hand.fingers);
  if (h.has("palm_width")) m.hand.palm_width = h.number("palm_width");
  try {
    scene::checkMorphology(m);
  } catch (const Error& e) {
    throw Error(c.origin() + ": " + e.what());
  }
  return m;
}

trial::JudgeSettings readJudge(const Config& c) {
  c.allowOnly({"hold_time", "margin", "slip_tolerance", "contact_grace", "disturbance"});
  trial::JudgeSettings j;
  j.hold_time = inRange(c, "hold_time", j.hold_time, 0.01, internal::kMaxPhaseTime, "s");
  j.margin = inRange(c, "margin", j.margin, 0, 1, "m");
  j.slip_tolerance = inRange(c, "slip_tolerance", j.slip_tolerance, 0, 1, "m");
  j.contact_grace = inRange(c, "contact_grace", j.contact_grace, 0, internal::kMaxPhaseTime, "s");
  j.disturbance = readDisturbance(c.section("disturbance"));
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

sim::HandSettings readHand(const Config& c, sim::HandSettings h) {
  c.allowOnly({"max_tension", "tendon_speed", "tendon_stiffness", "spring", "pulley_radii",
               "pulley_scale"});
  h.max_tension = inRange(c, "max_tension", h.max_tension, 0.1, 1000, "N a motor");
  h.tendon_speed = inRange(c, "tendon_speed", h.tendon_speed, 0.001, 10, "m/s");
  h.tendon_stiffness = inRange(c, "tendon_stiffness", h.tendon_stiffness, 1, 1e6, "N/m");
  h.spring = inRange(c, "spring", h.spring, 0, 10, "N m/rad");
  if (c.has("pulley_radii")) h.pulley_radii = c.numbers("pulley_radii", 3);
  const double scale = inRange(c, "pulley_scale", 1.0, 0.1, 10, "");
  for (double& r : h.pulley_radii) {
    if (!(r > 0 && r < 0.05))
      throw Error(c.where("pulley_radii") + ": each radius must lie in (0, 0.05) m");
    r *= scale;
  }
  return h;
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
          width, height, c.number("fov_deg", 63.0) * kPi / 180.0, near, far);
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

}  // namespace orangesim::scenario
