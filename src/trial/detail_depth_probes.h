// trial (internal): what a depth image shows around a world point, for placement.cc: the highest
// point near it and the middle of the top there. Pure geometry on the depth image; not part of
// the library's interface.
#pragma once

#include <opencv2/core.hpp>

#include "render/camera.h"

namespace orangesim::trial::internal {

// The highest point the depth image shows within `radius` m (horizontally) of `point`, or
// `lowest` when it shows none higher. The pixels searched lie around where `point` projects.
double highestSeen(const cv::Mat& depth, const render::Camera& camera, const Eigen::Vector3d& point,
                   double radius, double lowest);

// The highest point the depth image shows within `radius` m (horizontally) of `surface`: the top
// of the object there, wherever on it the grasp centre fell.
double highestNear(const cv::Mat& depth, const render::Camera& camera,
                   const Eigen::Vector3d& surface, double radius);

// The middle of the top the depth image shows near `surface`: the middle of the horizontal
// extent (world x and y) of the points within `radius` m (horizontally) that lie within `band` m
// of the highest of them, at that height; `surface` itself when none is seen. The extent's
// middle, not the points' mean: a tilted camera sees more of a top's far side (a mug's inner
// wall) than of its near side. A grasp from above comes down over it, wherever on the object's
// top or side the network's centre fell.
Eigen::Vector3d topMiddle(const cv::Mat& depth, const render::Camera& camera,
                          const Eigen::Vector3d& surface, double radius, double band);

}  // namespace orangesim::trial::internal
