// dataset (internal): the further views of one drop (DatasetOptions::scene_views). They look
// along the first view's optical axis, so that a grasp executed from the first view's rectangle
// (the approach along the optical axis: the dataset's protocol) is the grasp each of them
// would place too, and differ in distance, roll about the axis and where in the image the
// object lies. A successful grasp is carried into a further view only when the rectangle it
// makes there reads back (trial/placement.h) to about the grasp that was executed (hidden or
// cut-off grasps do not), and it is written there only when the grasp that rectangle places
// succeeds when executed too: near a grasp that held, one 2 mm away may not.
#pragma once

#include <opencv2/core.hpp>

#include "core/rng.h"
#include "grasp/rectangle.h"
#include "render/camera.h"
#include "trial/placement.h"

namespace orangesim::dataset::internal {

// A camera along `first`'s optical axis at a distance drawn from [min_distance, max_distance]
// from `target` (m), turned about the axis by a uniform roll, aimed past `target` by a lateral
// offset that keeps `target` in the middle half of the image and a sphere of `radius` around it
// inside the image.
render::Camera furtherView(const render::Camera& first, const Eigen::Vector3d& target,
                           double radius, double min_distance, double max_distance, Rng& rng);

// The rectangle that `rect` (seen by `from`, its centre `depth` m away along the optical axis)
// makes in `to`'s image, and its centre's depth there. Its jaw is left 0.
struct ViewRect {
  grasp::GraspRect rect;
  double depth = 0;  // m, along `to`'s optical axis
};
ViewRect rectInView(const grasp::GraspRect& rect, double depth, const render::Camera& from,
                    const render::Camera& to);

// Whether `rect`, placed over `depth` seen by `camera`, gives the grasp `executed`: the TCP
// within 2 mm, the closing direction within 1 degree and the opening within 2 mm of it. The
// grasp it places is kept in `placed` when given.
bool readsBackTo(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                 const trial::PlacementOptions& placement, const trial::GraspPlacement& aim,
                 const trial::PlacedGrasp& executed, trial::PlacedGrasp* placed = nullptr);

}  // namespace orangesim::dataset::internal
