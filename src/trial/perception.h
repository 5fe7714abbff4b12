// trial: perception, the seam between the simulator and a grasp-synthesis method. A proposer is
// given one depth image and the camera that took it and returns grasps in that image's pixels:
// ORANGE the best grasp of each orientation bin, a single-grasp method (GG-CNN) its best, a
// recorded method (a dataset's annotations, a prediction file) what it holds for that image.
// Implementations live outside the trial (src/proposers/), so the trial runs any of them, and
// tests/proposers/conformance_test.cc holds every one to the contract below.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/decode.h"
#include "render/camera.h"
#include "render/depth_camera.h"
#include "render/depth_noise.h"
#include "sim/world.h"

namespace orangesim::trial {

// What a proposer sees.
struct DepthView {
  cv::Mat depth;          // CV_32F metres along the optical axis; 0 (or NaN) where nothing is seen
  render::Camera camera;  // the intrinsics (pixels) and the optical frame in the world
  std::string name;       // the image's name where it has one (a dataset sample's); else ""
};

// The contract: propose() returns grasps in `view`'s pixels (centre inside the image, angle in
// [-pi/2, pi/2), a finite opening of 0 or more (a regressed width may be 0), a finite score; bin
// >= 0 and distinct for binned methods, -1 otherwise), the same grasps for the same view, and
// nothing rather than an error for a view without anything to grasp (all zeros) or one it holds
// nothing for. It throws orangesim::Error for a depth image of
// the wrong type. Not safe to share between threads: give each worker its own.
class GraspProposer {
 public:
  virtual ~GraspProposer() = default;
  virtual std::vector<grasp::DecodedGrasp> propose(const DepthView& view) const = 0;
  // One line on what proposes ("model models/default", "oracle (first annotated grasp)").
  virtual std::string describe() const = 0;
};

// The proposals sorted by score, highest first (equal scores keep their order).
std::vector<grasp::DecodedGrasp> rankedProposals(const GraspProposer& proposer,
                                                 const DepthView& view);
// The highest-scored proposal (the first of equals), if any.
std::optional<grasp::DecodedGrasp> bestProposal(const GraspProposer& proposer,
                                                const DepthView& view);

// What `camera` sees of `world` from the optical frame `world_from_optical`, as a proposer's view:
// the perfect rendered depth, or with `noise` what that sensor would read (render/depth_noise.h,
// drawn from `noise_seed`).
DepthView captureView(render::DepthCamera& camera, const sim::World& world,
                      const Pose& world_from_optical,
                      const std::optional<render::DepthNoise>& noise = std::nullopt,
                      std::uint64_t noise_seed = 0);

}  // namespace orangesim::trial
