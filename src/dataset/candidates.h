// dataset: grasp candidates drawn from a rendered image for annotation: centres on the object's
// mask, a grid of angles, an opening from the material that stands above the grasp height along
// the closing line, placed in the world by the dataset's protocol (trial/placement.h: the
// approach along the camera's optical axis to a fixed depth below the surface at the centre).
// Each comes as a Jacquard rectangle (image pixels) and as the gripper pose that executes it
// (world). A pre-filter drops only what the stroke cannot span; the trials decide the rest.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "grasp/rectangle.h"
#include "render/camera.h"
#include "trial/placement.h"

namespace orangesim::dataset {

struct CandidateOptions {
  int centers = 24;          // mask pixels drawn as grasp centres
  int angles = 6;            // evenly spaced over 180 degrees
  double margin = 0.01;      // m of opening beyond the material on each side
  double min_width = 0.003;  // m: thinner material is not a grasp
  // A pre-check on the contacts (0: off): keep a candidate only when, at both points where its
  // closing line leaves the material, the material's outward edge normal lies within this many
  // degrees of the closing direction: a parallel grasp needs its contacts about antipodal.
  double antipodal_deg = 0;
  trial::PlacementOptions placement;  // the gripper's stroke, descent, pad reach, clearance
  // The protocol's approach: Jacquard's optical axis, or a level closing (trial/placement.h).
  trial::ApproachAxis approach = trial::ApproachAxis::kOpticalAxis;
  // The placement of a rectangle by this protocol (the floor at z = 0).
  trial::GraspPlacement aim() const { return {0.0, approach}; }
};

struct Candidate {
  grasp::GraspRect rect;     // image pixels; jaw left 0 (it depends on the pads)
  trial::PlacedGrasp grasp;  // world
  double depth = 0;  // m at the centre pixel (the image scale: pixels per metre = fx / depth)
  // Degrees between the closing direction and the material's outward edge normal, the larger of
  // the two contacts (edge normals from the material within 4 mm of each contact point).
  double contact_angle_deg = 0;
};

// `depth` CV_32F metres (0 = nothing), `mask` CV_8U (non-zero on the object), both the camera's
// size. Deterministic for a given rng state; the pre-check draws nothing, so a stream gives the
// same candidates with it on, less the ones it rejects.
std::vector<Candidate> sampleCandidates(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera,
                                        const CandidateOptions& options, Rng& rng);

}  // namespace orangesim::dataset
