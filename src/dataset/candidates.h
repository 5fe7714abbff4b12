// dataset: grasp candidates drawn from a rendered image for annotation: centres on the object's
// mask where a parallel grasp can be centred, a grid of angles, an opening from the material that
// stands above the grasp height along the closing line, placed in the world by the dataset's
// protocol (trial/placement.h: the approach along the camera's optical axis to a fixed depth below
// the surface at the centre). Each comes as a Jacquard rectangle (image pixels) and as the gripper
// pose that executes it (world). A pre-filter drops only what the stroke cannot span; the trials
// decide the rest.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "grasp/rectangle.h"
#include "render/camera.h"
#include "trial/placement.h"

namespace orangesim::dataset {

// Where the candidates' centres are drawn: anywhere on the object's mask, or only where some
// closing line spans material the stroke can hold (graspableCentres): a bowl's rim, a mug's wall
// and handle, a torus's tube, which are a few percent of their masks.
enum class CentreSampling { kMask, kGraspable };

struct CandidateOptions {
  int centers = 24;  // grasp centres drawn per image
  CentreSampling centres = CentreSampling::kGraspable;
  int angles = 6;  // evenly spaced over 180 degrees
  // m of opening beyond the material on each side, as far as the stroke allows and as the space
  // seen beside the material leaves room for a finger `finger_thickness` thick, but never less
  // than `min_margin`: the pads come down beside material the camera sees only from above, and
  // a round object is widest below what it shows.
  double margin = 0.03;
  double min_margin = 0.01;
  double finger_thickness = 0.01;  // m, the free gripper's
  double min_width = 0.003;        // m: thinner material is not a grasp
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

// The mask pixels, every second row and column, through which at least one of 8 closing lines
// spans material (on the object, nearer than the descent beyond the pixel's depth) between
// `min_width` and the stroke less the least margins: where a parallel grasp can be centred.
std::vector<cv::Point> graspableCentres(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera,
                                        const CandidateOptions& options);

// `depth` CV_32F metres (0 = nothing), `mask` CV_8U (non-zero on the object), both the camera's
// size. Deterministic for a given rng state; the pre-check draws nothing, so a stream gives the
// same candidates with it on, less the ones it rejects.
std::vector<Candidate> sampleCandidates(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera,
                                        const CandidateOptions& options, Rng& rng);

}  // namespace orangesim::dataset
