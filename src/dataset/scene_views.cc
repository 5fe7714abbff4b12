#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "dataset/detail_scene_views.h"

namespace orangesim::dataset::internal {

render::Camera furtherView(const render::Camera& first, const Eigen::Vector3d& target,
                           double radius, double min_distance, double max_distance, Rng& rng) {
  const render::CameraIntrinsics& k = first.intrinsics();
  const Eigen::Matrix3d r = first.worldFromOptical().rotation();
  const double distance = uniform(rng, min_distance, max_distance);
  const double roll = uniform(rng, -kPi, kPi);
  // The object's centre stays in the middle half of the image (where a model's centred crop
  // looks) and the object inside the image, a tenth of its half-width to spare.
  const double half_tan = 0.5 * std::min(k.width / k.fx, k.height / k.fy);
  const double reach =
      std::min(0.25 * distance * half_tan, std::max(0.0, 0.9 * distance * half_tan - radius));
  const double shift = reach * std::sqrt(uniform(rng, 0, 1));
  const double bearing = uniform(rng, -kPi, kPi);
  const Eigen::Vector3d aim =
      target + shift * (std::cos(bearing) * r.col(0) + std::sin(bearing) * r.col(1));
  Pose pose = Pose::Identity();
  pose.linear() = r * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).matrix();
  pose.translation() = aim - distance * r.col(2);
  return render::Camera(k, pose);
}

ViewRect rectInView(const grasp::GraspRect& rect, double depth, const render::Camera& from,
                    const render::Camera& to) {
  const Eigen::Vector3d centre =
      from.deproject(rect.center.col + 0.5, rect.center.row + 0.5, depth);
  const Eigen::Vector2d dir = trial::openingDirection(rect.angle);
  const Eigen::Vector3d along =
      from.worldFromOptical().rotation() * Eigen::Vector3d(dir.x(), dir.y(), 0);
  const double half = 0.5 * rect.opening * depth / from.intrinsics().fx;
  const Eigen::Vector3d c = to.project(centre), a = to.project(centre + half * along),
                        b = to.project(centre - half * along);
  const Eigen::Vector2d span = (a - b).head<2>();
  ViewRect out;
  out.rect.center = {c.y() - 0.5, c.x() - 0.5};
  out.rect.opening = span.norm();
  out.rect.angle = grasp::wrapAngle(std::atan2(-span.y(), span.x()));
  out.depth = c.z();
  return out;
}

bool readsBackTo(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                 const trial::PlacementOptions& placement, const trial::GraspPlacement& aim,
                 const trial::PlacedGrasp& executed, trial::PlacedGrasp* placed) {
  trial::PlacedGrasp g;
  if (!trial::graspFromRect(rect, depth, camera, placement, g, aim)) return false;
  if (placed) *placed = g;
  const double cos_tolerance = std::cos(degreesToRadians(1.0));
  const Eigen::Matrix3d a = g.tcp.rotation(), b = executed.tcp.rotation();
  // The gripper is symmetric about its approach: a closing direction and its reverse are one.
  return (g.tcp.translation() - executed.tcp.translation()).norm() <= 0.002 &&
         a.col(0).dot(b.col(0)) >= cos_tolerance &&
         std::abs(a.col(1).dot(b.col(1))) >= cos_tolerance &&
         std::abs(g.opening - executed.opening) <= 0.002;
}

}  // namespace orangesim::dataset::internal
