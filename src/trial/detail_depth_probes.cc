#include "trial/detail_depth_probes.h"

#include <algorithm>
#include <cmath>

#include "trial/placement.h"

namespace orangesim::trial::internal {
namespace {

// Calls `f(p)` for every world point p the depth image shows within `radius` m (horizontally) of
// `point`, searching the pixels around where `point` projects; false when it projects behind the
// camera.
template <typename F>
bool forEachSeenNear(const cv::Mat& depth, const render::Camera& camera,
                     const Eigen::Vector3d& point, double radius, F f) {
  const Eigen::Vector3d uv = camera.project(point);
  if (uv.z() <= 0) return false;
  // Twice the span at the point's depth: what stands nearer the camera looks larger.
  const int reach = std::max(2, int(std::ceil(2 * radius * camera.intrinsics().fx / uv.z())));
  const int r0 = int(std::floor(uv.y())), c0 = int(std::floor(uv.x()));
  for (int r = r0 - reach; r <= r0 + reach; ++r)
    for (int c = c0 - reach; c <= c0 + reach; ++c) {
      const float z = depthAt(depth, r, c);
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p = camera.deproject(c + 0.5, r + 0.5, z);
      if ((p - point).head<2>().norm() <= radius) f(p);
    }
  return true;
}

}  // namespace

double highestSeen(const cv::Mat& depth, const render::Camera& camera, const Eigen::Vector3d& point,
                   double radius, double lowest) {
  double top = lowest;
  forEachSeenNear(depth, camera, point, radius,
                  [&](const Eigen::Vector3d& p) { top = std::max(top, p.z()); });
  return top;
}

double highestNear(const cv::Mat& depth, const render::Camera& camera,
                   const Eigen::Vector3d& surface, double radius) {
  return highestSeen(depth, camera, surface, radius, surface.z());
}

Eigen::Vector3d topMiddle(const cv::Mat& depth, const render::Camera& camera,
                          const Eigen::Vector3d& surface, double radius, double band) {
  const double top = highestNear(depth, camera, surface, radius);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  forEachSeenNear(depth, camera, surface, radius, [&](const Eigen::Vector3d& p) {
    if (p.z() < top - band) return;
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  });
  if (!(lo.x() <= hi.x())) return surface;
  const Eigen::Vector2d middle = 0.5 * (lo + hi);
  return Eigen::Vector3d(middle.x(), middle.y(), top);
}

}  // namespace orangesim::trial::internal
