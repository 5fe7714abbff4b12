#include "trial/perception.h"

#include <algorithm>

namespace orangesim::trial {

std::vector<grasp::DecodedGrasp> rankedProposals(const GraspProposer& proposer,
                                                 const DepthView& view) {
  std::vector<grasp::DecodedGrasp> proposals = proposer.propose(view);
  std::stable_sort(proposals.begin(), proposals.end(),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
  return proposals;
}

std::optional<grasp::DecodedGrasp> bestProposal(const GraspProposer& proposer,
                                                const DepthView& view) {
  const std::vector<grasp::DecodedGrasp> ranked = rankedProposals(proposer, view);
  if (ranked.empty()) return std::nullopt;
  return ranked.front();
}

DepthView captureView(render::DepthCamera& camera, const sim::World& world,
                      const Pose& world_from_optical,
                      const std::optional<render::DepthNoise>& noise, std::uint64_t noise_seed) {
  render::Frame frame = camera.capture(world, world_from_optical);
  if (noise) frame.depth = render::noisyDepth(frame.depth, camera.intrinsics(), *noise, noise_seed);
  const cv::Mat depth =
      cv::Mat(frame.height, frame.width, CV_32F, const_cast<float*>(frame.depth.data())).clone();
  return {depth, render::Camera(camera.intrinsics(), world_from_optical), ""};
}

}  // namespace orangesim::trial
