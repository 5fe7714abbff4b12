// scenario: the readers of the sections scenario files share (physics, judge, hand, camera)
// and the grasp frame from two directions. Each checks its keys and values and throws Error
// naming file, line and key.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/config.h"
#include "render/camera.h"
#include "scene/morphology.h"
#include "sim/hand_controller.h"
#include "sim/scene.h"
#include "sim/world_settings.h"
#include "trial/judge.h"

namespace orangesim::scenario {

// physics: {time_step, substeps, solver_iterations, contact_erp, friction_erp, global_cfm,
// linear_slop, warm_start, split_impulse, friction_anchors, multipoint_iterations,
// collision_margin, max_linear_speed, max_angular_speed, max_penetration, ...}. `sections`:
// keys the caller reads itself (an experiment's per-arm physics).
sim::WorldSettings readPhysics(const Config& c, sim::WorldSettings defaults = {},
                               const std::vector<std::string>& sections = {});

// object_properties: {rolling_friction, spinning_friction, mass (kg) or mass_scale, scale}: the
// object's properties that object_friction (lateral) does not set; none keeps the URDF's. The
// scale (0.2-5) makes the object bigger or smaller about its frame on the table, of the same
// density (scene::scaledObjectVariant); a mass or mass_scale applies after it.
struct ObjectProperties {
  sim::BodyProperties body;
  double scale = 1;
};
ObjectProperties readObjectProperties(const Config& c);

// The keys of the object and the effector that hold files and the experiment file share:
// object_friction (0-10; -1 when not given: the URDF's), object_properties, morphology,
// effector_friction (>= 0; -1: the URDF's) and gripper_force (N per finger, > 0; -1: the URDF's).
struct ObjectAndEffector {
  double object_friction = -1;
  ObjectProperties object;
  scene::Morphology morphology;
  double effector_friction = -1, gripper_force = -1;
};
ObjectAndEffector readObjectAndEffector(const Config& c);

// Copies them into a scenario (a hold scenario or a robot trial's), which has the same fields;
// the morphology stays with the caller (the robot experiment keeps one for both arms).
template <typename Scenario>
void applyObjectAndEffector(const ObjectAndEffector& keys, Scenario& s) {
  s.object_friction = keys.object_friction;
  s.object_properties = keys.object.body;
  s.object_scale = keys.object.scale;
  s.effector_friction = keys.effector_friction;
  s.gripper_force = keys.gripper_force;
}

// morphology: {gripper: {pad_width, pad_length, stroke (m)}, hand: {phalanx_scale (one number
// for every finger, or {thumb, index, middle, ring, little}), fingers (2-5), palm_width (m)}}:
// the effectors' URDFs changed at run time (scene/morphology.h).
scene::Morphology readMorphology(const Config& c);

// judge: {hold_time, margin, slip_tolerance, contact_grace, disturbance {enabled (true when the
// section has any key), shake_amplitude, shake_angle, shake_frequency, shake_cycles, pull_rate,
// pull_max}}
trial::JudgeSettings readJudge(const Config& c);

// hand: {max_tension (N), tendon_speed (m/s), tendon_stiffness (N/m), spring (N*m/rad),
// pulley_radii [proximal, middle, distal] (m), pulley_scale (multiplies them)}, over `defaults`.
sim::HandSettings readHand(const Config& c, sim::HandSettings defaults);

// A scenario's `camera` section: {width, height, fov_deg (horizontal) or fx, fy, cx, cy, near,
// far} (defaults: ROBOT.md's head camera) and, for a free camera, {position, look_at} (world, m).
struct SceneCamera {
  render::CameraIntrinsics intrinsics = render::astraIntrinsics();
  std::optional<Eigen::Vector3d> position, look_at;
};
SceneCamera readSceneCamera(const Config& c);

// The rotation whose `primary` column is `a` and whose `secondary` column is `b` made
// orthogonal to it (right-handed); throws Error naming `what` when they are parallel or zero.
Eigen::Matrix3d frameFromAxes(const Eigen::Vector3d& a, int primary, const Eigen::Vector3d& b,
                              int secondary, const std::string& what);

}  // namespace orangesim::scenario
