// dataset: Jacquard-style dataset generation in the simulator. Each image is one object
// dropped from a random pose onto a plane (or stood upright on it) and left to settle, seen by a
// camera from 0.5 to 1 m (optionally tilted), rendered as perfect and sensor depth, RGB and mask;
// grasp candidates are drawn over it (candidates.h) and each is executed by the free-floating
// parallel gripper (annotation_trial.h). The successful ones are written as Jacquard rectangles,
// one line per jaw size that succeeded. Files per image, under DIR/<object>/ (Jacquard's layout):
//   <view>_<object>_perfect_depth.tiff, _stereo_depth.tiff, _RGB.png, _mask.png
//   <view>_<object>_scene.json   the scene (object, pose, camera) and the image's statistics
//   <view>_<object>_grasps.txt   written last: an image is done once it exists (--resume)
// plus the object's <object>.urdf and .obj, DIR/generation_log.jsonl (one line per image) and
// DIR/generation.json (the options that decide the images: --resume insists on the same ones).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dataset/annotation_trial.h"
#include "dataset/candidates.h"
#include "dataset/object_family.h"

namespace orangesim::dataset {

struct DatasetOptions {
  std::string out;
  int images = 100;
  // Procedural families, in turn; `ycb` (the five YCB objects of objects/, copied into the
  // dataset) replaces them: the YCB objects are a test set of their own.
  std::vector<ObjectFamily> families = allObjectFamilies();
  bool ycb = false;
  int views = 2;  // images per object
  // Images per drop: every `scene_views` consecutive views of an object show one drop, the first
  // from a camera drawn as below, the others along its optical axis from another distance, roll
  // and offset (the approach of the dataset's protocol is the same there). The candidates are
  // drawn and executed in the first; each success is carried into every view where its
  // rectangle reads back to about the grasp executed, executed again as that view places it,
  // and written there when it succeeds.
  int scene_views = 1;
  // The share of images whose object is stood on the plane as made (upright, a random turn about
  // the vertical) instead of dropped from a random orientation: the robot's table holds objects
  // standing, as the YCB experiment places them.
  double upright = 0;
  // The share of drops set on a finite table (annotation_trial.h, TableTop) instead of the
  // plane, with the floor below it: the robot's head camera sees the table's edge beside the
  // object, and a model trained on the plane alone proposes grasps along it. The near edge lies
  // 1 to 15 cm beyond the object's footprint (drawTable, generate_image.cc), never where the
  // trial carries the object.
  double table = 0;
  std::uint64_t seed = 1;
  // The number of the first object (its folder 0NNNN_<family>): a set begun at N holds the
  // objects and drops that a set of the same seed would hold from its Nth object on, so that two
  // runs side by side in one tree (one on the plane, one on tables, say) have no name twice.
  int first_object = 0;
  int jobs = 1;         // processes
  bool resume = false;  // skip the images that are done
  // Shard K of N (1-based): only the objects whose number is K-1 modulo N, into a folder of the
  // shard's own (generation.json records the shard); mergeDatasets (dataset_merge.h) joins the
  // shards into the set an unsharded run makes.
  int shard_index = 1, shard_count = 1;
  int image_size = 1024;
  double fov_deg = 40;                            // horizontal (and vertical: square images)
  double min_distance = 0.5, max_distance = 1.0;  // m from the camera to the object
  double min_tilt_deg = 0, max_tilt_deg = 0;      // from straight down, drawn between
  CandidateOptions candidates;
  // Jaw sizes (cm): every candidate is executed with the first; those that succeed, with the
  // others too. Every written line was executed and succeeded.
  std::vector<int> jaws{2, 1, 4};
  GraspTrialSettings trial;
  ObjectRanges ranges;
  double settle_time = 4.0;  // s at most for the drop
  // Also write <view>_<object>_candidates.jsonl (candidateLogPath): every candidate with its
  // rectangle, contact angle and the first jaw's outcome (for measuring what a pre-check would
  // keep, and for dataset draw --candidates); not part of the dataset.
  bool log_candidates = false;
  bool progress = true;
};

struct ImageRecord {
  int index = 0;
  std::string name;  // "<view>_<object>"
  std::string family;
  // candidates and trials: those executed in this image's drop, counted on its first image only.
  // successes: the distinct successful grasps annotated here (jaw sizes aside), of which
  // `reused` were carried from the drop's first view (and executed again from this one).
  int candidates = 0, trials = 0, successes = 0, reused = 0, lines = 0;
  double seconds = 0;
  double trial_seconds = 0;  // wall time spent executing grasps
};

struct DatasetSummary {
  int images = 0;   // in the dataset now
  int resumed = 0;  // of which done before this run
  long candidates = 0, trials = 0, lines = 0;
  long successes = 0;        // executed grasps that succeeded (first jaw)
  long annotated = 0;        // distinct successful grasps annotated, over every image
  double seconds = 0;        // this run
  double trial_seconds = 0;  // this run, summed over processes
  int processes = 0;         // this run's worker processes
  int objects = 0;
};

// Throws Error for bad options, a folder that already holds a dataset without `resume`, or a
// machine without EGL. `project_root` locates robots/ (and objects/ for the YCB set).
DatasetSummary generateDataset(const DatasetOptions& options, const std::string& project_root);

// The candidate log (DatasetOptions::log_candidates) beside the image whose files begin with
// `stem` (a path without its "_grasps.txt" or "_perfect_depth.tiff").
std::string candidateLogPath(const std::string& stem);

// The images of one drop (DatasetOptions::scene_views), `index` the first of them, in this
// process (what each worker runs): exposed for tests.
std::vector<ImageRecord> generateScene(const DatasetOptions& options,
                                       const std::string& project_root, int index);

}  // namespace orangesim::dataset
