// grasp: a sample dataset in Jacquard's layout drawn analytically — boxes and cylinders on a
// plane seen straight from above (orthographic), with dense, overlapping antipodal annotations
// at several jaw sizes. A stand-in for real data until the simulator generates it; tests use it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

struct SynthOptions {
  int images = 100;
  std::uint64_t seed = 1;
  int image_size = 1024;        // pixels, square (Jacquard's size)
  double scene_width = 0.40;    // metres seen across the image
  double camera_height = 0.80;  // metres from the camera to the plane
  int views_per_object = 5;     // images per object folder, each a new random placement
  int max_objects = 2;          // objects per image: 1 .. max_objects
  double max_opening = 0.10;    // metres (Jacquard's 10 cm stroke)
  std::vector<double> jaws{0.01, 0.02, 0.03, 0.04, 0.06};  // metres, as Jacquard's
  double clearance = 0.005;      // metres added on each side of the contact width
  double position_step = 0.01;   // metres between grasp centres along a face
  double face_margin = 0.005;    // metres: grasp centres stay this far inside a face's ends
  double angle_step_deg = 10.0;  // degrees between grasp angles
  double friction = 0.4;         // antipodal tilt allowed up to atan(friction)
  bool stereo = false;           // also write _stereo_depth.tiff (perfect depth + noise)
  double stereo_noise = 0.001;   // metres, standard deviation
};

// One object of a scene, in image pixels: centre, yaw (the GraspRect angle convention),
// extents along its own axes and height (metres).
struct SynthObject {
  enum class Shape { kBox, kUprightCylinder, kLyingCylinder } shape = Shape::kBox;
  ImagePoint center;
  double yaw = 0;      // radians
  double length = 0;   // pixels along the yaw axis (cylinders: diameter when upright)
  double breadth = 0;  // pixels across it (lying cylinder: diameter)
  double height = 0;   // metres (lying cylinder: its diameter)
};

struct SynthScene {
  std::vector<SynthObject> objects;
  cv::Mat depth;                  // metres, CV_32F
  cv::Mat mask;                   // CV_8U, 255 on objects
  cv::Mat rgb;                    // CV_8UC3
  std::vector<GraspRect> grasps;  // image pixels, one line per jaw size
};

// Scene `index` of a run with `options` (random placement drawn from seed and index).
SynthScene synthesizeScene(const SynthOptions& options, int index);

struct SynthSummary {
  int images = 0;
  long grasps = 0;
  double seconds = 0;
};

// Writes options.images scenes under `out_dir` as <object>/<i>_<object>_{grasps.txt,
// perfect_depth.tiff,RGB.png,mask.png}; throws Error naming the file that cannot be written.
SynthSummary writeSyntheticDataset(const std::string& out_dir, const SynthOptions& options,
                                   bool progress = true);

}  // namespace orangesim::grasp
