// dataset: Jacquard's simulated grasp trial (PHYSICS.md "How others judge success") with the
// free-floating parallel gripper: from a pre-grasp pose the gripper comes down its approach axis
// to the grasp, closes, lifts the object (trial/execution.h: the execution sequence every grasp
// goes through), carries it sideways and puts it down. The grasp
// succeeds when the object ends up at the new place, carried there by friction alone. Dataset
// annotation and the simulated grasp test both run it, from the same scene description, so a
// grasp replays to the same outcome.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "sim/scene.h"
#include "sim/world_settings.h"
#include "trial/placement.h"

namespace orangesim::dataset {

// The protocol's physics: 240 Hz as the robot's holds, at most 15 solver iterations a step where
// they take 50 (docs/RESULTS.md, "A cheaper trial"). On 48 images the same candidates succeed as
// often either way, and the outcomes that differ go both ways as many times (90 and 91 of 1,381),
// about as many as differ between two runs at 50 iterations whose tolerance alone moves tenfold:
// a sixth of the outcomes lie that close to the edge. At 10 iterations fewer succeed; at 120 Hz
// more do (pears, spheres and tori held at 120 Hz slip out at 240 Hz).
sim::WorldSettings annotationPhysics();

struct GraspTrialSettings {
  double pregrasp = 0.08;         // m back along the approach axis
  double approach_speed = 0.3;    // m/s
  double close_time = 0.8;        // s at most; the fingers close at 0.05 m/s
  double lift = 0.10;             // m up (world z)
  double carry = 0.10;            // m along world +x
  double speed = 0.3;             // m/s while lifting, carrying and putting down
  double release_time = 0.15;     // s after the fingers open
  double place_tolerance = 0.03;  // m: how far from the new place the object may end
  // Fraction of `lift` the object's centre of mass must rise (less than 1: an object held by its
  // rim or handle swings and hangs lower than the fingers).
  double min_lift = 0.3;
  sim::WorldSettings physics = annotationPhysics();
};

// A finite table under the object (DatasetOptions::table), as the robot's head camera sees one:
// its top at z = 0 where the plane's is, so that the object rests on it as it settled on the
// plane, and a floor `height` below, which the camera sees past the table's edges.
struct TableTop {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // m, world
  Eigen::Vector2d size = Eigen::Vector2d(1.2, 0.8);  // m, along the table's own x and y
  double yaw = 0;                                    // rad, the table's x from world x
  double height = 0.72;                              // m, from the floor to the top
};

// The world of one dataset image: a plane (top at z = 0), or a table, and one object at rest on
// it.
struct TrialScene {
  std::string object_urdf;
  Pose object_pose = Pose::Identity();  // root link frame, world
  double plane_friction = 1.0;          // the plane's, or the table top's
  std::optional<TableTop> table;        // none: the plane
};
// The scene's ground (the 2 x 2 m plane, top at z = 0, or the table, 5 cm thick, and a 10 x 10 m
// floor) and object, stepped with `physics`.
sim::SceneDescription planeScene(const TrialScene& scene, const sim::WorldSettings& physics);

struct TrialOutcome {
  bool success = false;
  // "success", "missed" (no finger touches after closing), "not lifted", "dropped" (lost while
  // carrying or putting down), "not at the place", "sim error"
  std::string reason;
  std::string detail;
  double lifted = 0;       // m the object rose at the top of the lift
  double place_error = 0;  // m from the new place at the end
  long steps = 0;
  double solver_iterations = 0;  // mean per step
};

class GraspTrials {
 public:
  // Parses the object's and each jaw's gripper URDF once; throws Error for bad files or jaws.
  GraspTrials(const TrialScene& scene, const std::string& project_root,
              const GraspTrialSettings& settings, const std::vector<int>& jaws_cm);
  ~GraspTrials();

  // Builds a fresh world and runs one trial of `grasp` with pads `jaw_cm` wide (1, 2, 3, 4 or 6
  // cm). Never throws for physics: a blow-up is an outcome with reason "sim error". Throws Error
  // for a jaw not given to the constructor.
  TrialOutcome run(const trial::PlacedGrasp& grasp, int jaw_cm) const;

  // What a geometric pre-check can know of a trial of `grasp` before it runs, nothing stepped:
  // the gripper is put, its fingers open, at the poses of its approach (every 5 mm, down to the
  // grasp) and then at the grasp with its fingers at every 2 mm of their closing, in a world
  // kept for these queries (so calls must not overlap). The candidate log records it; on the
  // robot-like views neither number separates the successes (docs/RESULTS.md, "A wider opening").
  struct Reach {
    // Whether any part of it comes within 3 mm of the object. Where none does, the object stays
    // at rest untouched and the fingers close on nothing: the trial ends "missed" for certain.
    bool touchable = false;
    // The least distance (m) between the open gripper and the object along the approach,
    // negative where they overlap: how deep the pads come down into what they should pass.
    // +infinity beyond 3 mm.
    double approach_clearance = 0;
  };
  Reach reach(const trial::PlacedGrasp& grasp, int jaw_cm) const;

  const GraspTrialSettings& settings() const { return settings_; }

 private:
  struct Jaw;
  // The prepared gripper with `jaw_cm` jaws; throws Error naming `what` asked for another.
  Jaw& jaw(int jaw_cm, const char* what) const;
  GraspTrialSettings settings_;
  TrialScene scene_;
  std::map<int, std::unique_ptr<Jaw>> jaws_;
};

}  // namespace orangesim::dataset
