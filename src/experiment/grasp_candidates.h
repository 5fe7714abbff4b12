// experiment: grasp candidates drawn from a rendered image for dataset annotation: centres on the
// object's mask, a grid of angles, an opening from the material that stands above the grasp
// height along the closing line, the approach along the camera's optical axis to a fixed depth
// below the surface at the centre. Each comes as a Jacquard rectangle (image pixels) and as the
// gripper pose that executes it (world). A pre-filter drops only what the 9 cm stroke cannot
// span; the trials decide the rest.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "experiment/grasp_trial.h"
#include "grasp/rectangle.h"
#include "render/camera.h"

namespace orangesim::experiment {

struct CandidateOptions {
  int centers = 24;                // mask pixels drawn as grasp centres
  int angles = 6;                  // evenly spaced over 180 degrees
  double margin = 0.01;            // m of opening beyond the material on each side
  double max_opening = 0.09;       // m, the gripper's stroke
  double min_width = 0.003;        // m: thinner material is not a grasp
  double descent = 0.02;           // m: the TCP goes this far beyond the surface at the centre
  double pad_reach = 0.055;        // m: the pads reach this far beyond the TCP along the approach
  double plane_clearance = 0.003;  // m: the pads' tips stay this far above the plane z = 0
};

struct Candidate {
  grasp::GraspRect rect;  // image pixels; jaw left 0 (it depends on the pads)
  GraspCandidate trial;   // world; jaw_cm left to the caller
  double depth = 0;       // m at the centre pixel (the image scale: pixels per metre = fx / depth)
};

// `depth` CV_32F metres (0 = nothing), `mask` CV_8U (non-zero on the object), both the camera's
// size. Deterministic for a given rng state.
std::vector<Candidate> sampleCandidates(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera,
                                        const CandidateOptions& options, Rng& rng);

// The world pose and opening that execute an image rectangle (a prediction or an annotation)
// seen by `camera` over `depth`: the approach along the optical axis to `options.descent` beyond
// the depth at the centre (the median of the valid depths around it), less where the depth
// under the pads shows something they would hit first, and kept clear of the plane. Returns
// false when the centre has no valid depth or the pads could not reach 1 cm down the material.
// `placement` says where the floor is and what the approach follows: the optical axis (the
// dataset's protocol), the camera ray through the centre pixel, or the surface normal there.
enum class ApproachAxis {
  kOpticalAxis,
  kRay,
  // Into the surface, against the normal of a plane fitted to the depth within 1.5 cm of the
  // centre: a side grasp on a can's wall, a top grasp on its lid. The ray where too little of
  // the surface is seen.
  kSurfaceNormal,
  // Level, along the ray's horizontal part, into the object's front at half its height below the
  // centre's surface point (from the depth and floor_z; at least side_clearance above the
  // floor), the closing level too: the side wrap of a power grasp, where the free hand holds
  // the YCB objects. The rectangle gives the place and the opening; its angle is not used.
  // Objects too low for that are wrapped pitched down (GraspPlacement::low_pitch).
  kSide,
};
struct GraspPlacement {
  double floor_z = 0;  // m, world height of the surface the object stands on
  ApproachAxis approach = ApproachAxis::kOpticalAxis;
  // m added on each side of the rectangle's opening (within options.max_opening): a robot opens
  // wider than a regressed width, which errs short, so that its pads come down clear of the
  // material.
  double opening_margin = 0;
  double side_clearance = 0.05;  // m, kSide: the TCP's least height above the floor
  // kSide on an object too low to be wrapped level at half its height (the highest point seen
  // within 5 cm of the centre under twice side_clearance): the approach pitches down by
  // low_pitch (rad; 0 keeps it level), the closing stays level, and the TCP may come down to
  // low_clearance above the floor.
  double low_pitch = 0;
  double low_clearance = 0.04;
};
bool graspFromRect(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                   const CandidateOptions& options, GraspCandidate& out,
                   const GraspPlacement& placement = {});

}  // namespace orangesim::experiment
