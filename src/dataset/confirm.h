// dataset: confirming a generated set's grasps. A trial's outcome can hang on less than a
// micrometre (docs/RESULTS.md, "Grasps that hold twice"): a grasp that succeeded once may fail
// when put a pixel aside, and a model cannot put a grasp within a micrometre of a label. Each
// annotated grasp is executed again, its rectangle moved by `jitter` (metres at the grasp, in a
// random direction of the image) and turned by `turn` (either way), `repeats` times, and kept
// only when every one succeeds. The confirmed set mirrors the source (its other files linked, its
// grasps files rewritten), so that the object-wise split and the images stay the same.
#pragma once

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "grasp/rectangle.h"
#include "render/camera.h"

namespace orangesim::dataset {

struct ConfirmOptions {
  std::string dataset;    // the source set (made by `orangesim dataset generate`)
  std::string out;        // the confirmed set
  double jitter = 0.002;  // m across the image at the grasp's depth
  double turn = 0.05;     // rad
  int repeats = 1;        // executions a grasp must all survive
  std::uint64_t seed = 1;
  int jobs = 1;  // processes
  bool resume = false;
  bool progress = true;
};

struct ConfirmSummary {
  int images = 0, resumed = 0;
  long lines = 0, kept = 0, trials = 0;
  int images_with_grasps_before = 0, images_with_grasps_after = 0;
  double seconds = 0;  // this run's (not the resumed images')
};

// `rect` moved `jitter` m in a random image direction (through the camera's focal length at
// `depth_m` m) and turned by +-`turn` rad, its angle kept within [-pi/2, pi/2).
grasp::GraspRect jitteredRect(const grasp::GraspRect& rect, double depth_m, double fx,
                              double jitter, double turn, Rng& rng);

// A stable stream seed for one image of a run (FNV-1a of its name mixed with the run's seed),
// whatever the order or count of the images.
std::uint64_t imageSeed(std::uint64_t seed, const std::string& image);

// Writes OUT as described above: OUT/confirm_log.jsonl (one line per image, as it finishes) and
// OUT/generation.json (the source's options and a "confirmed" section). Throws Error for a
// source that is no generated set, an OUT that holds another run (without --resume, or made with
// other options), or a bad option.
ConfirmSummary confirmDataset(const ConfirmOptions& options, const std::string& project_root);

}  // namespace orangesim::dataset
