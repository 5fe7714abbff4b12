// trial: the pictures of a robot trial, for people: the head camera's depth with each bin's
// grasp drawn over it, and the scene from the side when the trial ended.
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/rectangle.h"
#include "render/depth_camera.h"
#include "sim/world.h"

namespace orangesim::trial {

// A grasp as drawn: its rectangle (head camera pixels), its bin, and whether it was executed.
struct DrawnGrasp {
  grasp::GraspRect rect;
  int bin = -1;
  bool executed = false;
};

// BGR: the middle of the head view (where the network looks), doubled, each bin's grasp in its
// own colour, the executed one marked with a ring.
cv::Mat drawGraspsOnDepth(const cv::Mat& head_depth, const std::vector<DrawnGrasp>& grasps);

// The camera that pictures the scene from the front left, above the table (480 x 360, 50 deg).
std::unique_ptr<render::DepthCamera> makeSideCamera();
// BGR: what the side camera sees of `world` now.
cv::Mat sideView(render::DepthCamera& camera, const sim::World& world);
// The scene 0.45 m from `target` (world, m), seen from outside the arm's side of it, a little
// from above and from beyond (`side` +1: the left arm's, world +y; -1: the right's).
cv::Mat closeUp(render::DepthCamera& camera, const sim::World& world, const Eigen::Vector3d& target,
                double side);

}  // namespace orangesim::trial
