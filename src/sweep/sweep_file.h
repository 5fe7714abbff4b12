// sweep: sensitivity sweeps — one scenario (the robot experiment or free-effector holds) rerun
// while settings change along axes, every trial's record appended to one JSON-lines file, sharded
// deterministically over processes or a cluster's tasks, merged and reported with success rates
// and their intervals. This header: the sweep file and the points it spans.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/config.h"

namespace orangesim::sweep {

enum class SweepKind {
  kRobot,  // `experiment:` a robot experiment file (orangesim run's)
  kHold,   // `holds:` free-effector hold files (orangesim hold's)
};

// One swept setting: a scenario key (as `--set` takes it) and the values it takes, each as the
// YAML text `--set` would be given.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// One combination of the axes' values.
struct SweepPoint {
  int index = 0;
  // (axis key, value as YAML text), in the axes' order.
  std::vector<std::pair<std::string, std::string>> values;
  // The sweep's fixed `set`, then one override per axis: what the scenario is read with.
  std::vector<ConfigOverride> overrides;
};

struct Sweep {
  std::string name;
  std::string path;  // the sweep file
  SweepKind kind = SweepKind::kRobot;
  std::string experiment;          // kRobot: the base experiment file (resolved)
  std::vector<std::string> holds;  // kHold: the base hold files (resolved)
  std::uint64_t seed = 1;
  int trials = 1;  // per point, object (or hold file) and arm
  // Every point's trial k runs from the same seed (common random numbers: the same object
  // placements and camera noise at every value, so a difference between points is the swept
  // setting's); false: each point draws its own (seeded by the sweep seed and the point).
  bool common_seeds = true;
  // kHold: each trial's grasp position moved by up to this (m, uniform along world x, y, z),
  // seeded by the trial, so that a point's trials differ.
  double hold_jitter = 0;
  std::vector<ConfigOverride> fixed;  // `set`: overrides of every point
  std::vector<SweepAxis> axes;
  bool zip = false;  // axes taken side by side (equal lengths) instead of as a grid
  std::vector<SweepPoint> points;
};

// name, experiment (or holds: [files]), seed, trials, seeds (common or per_point), jitter (holds
// only), combine (grid or zip), set {KEY: VALUE}, axes [{key, values: [...]} or {key, range:
// {from, to, count, spacing: linear or log}}]. Paths are relative to the sweep file. Throws Error
// naming file, line and key. The points' scenarios are not read here (runSweep reads every one
// before any trial).
Sweep loadSweep(const std::string& path);

// The point's values as "key=value, key=value".
std::string describe(const SweepPoint& point);

// The seed trial k of `point` runs from (see Sweep::common_seeds): never depends on which shard
// or process runs it.
std::uint64_t pointSeed(const Sweep& sweep, int point);

}  // namespace orangesim::sweep
