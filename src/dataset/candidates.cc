#include "dataset/candidates.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace orangesim::dataset {

using trial::depthAt;
using trial::openingDirection;

namespace {

// Degrees between `outward` (unit, image) and the material's outward edge normal at `contact`:
// the normal points away from the centroid of the material within `radius` px of the contact.
template <typename Occupied>
double edgeAngle(const Eigen::Vector2d& contact, const Eigen::Vector2d& outward, double radius,
                 const Occupied& occupied) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const int reach = int(std::ceil(radius));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx * dx + dy * dy > radius * radius) continue;
      const Eigen::Vector2d offset(dx, dy);
      if (occupied(contact + offset)) sum += offset;
    }
  if (sum.norm() < 1e-9) return 0;
  const Eigen::Vector2d normal = -sum.normalized();
  return radiansToDegrees(std::acos(std::clamp(normal.dot(outward), -1.0, 1.0)));
}

}  // namespace

std::vector<Candidate> sampleCandidates(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera, const CandidateOptions& o,
                                        Rng& rng) {
  std::vector<cv::Point> on_object;
  cv::findNonZero(mask, on_object);
  std::vector<Candidate> out;
  if (on_object.empty()) return out;
  const double fx = camera.intrinsics().fx;
  for (int k = 0; k < o.centers; ++k) {
    const cv::Point p = on_object[std::size_t(uniformInt(rng, 0, int(on_object.size()) - 1))];
    const double offset = uniform(rng, 0, 1);
    const double d = depthAt(depth, p.y, p.x);
    if (!(d > 0)) continue;
    const double px_per_m = fx / d;
    // Material the pads must enclose: on the object and above the TCP's depth.
    auto occupied = [&](const Eigen::Vector2d& q) {
      const int c = int(std::floor(q.x())), r = int(std::floor(q.y()));
      if (r < 0 || c < 0 || r >= mask.rows || c >= mask.cols || !mask.at<std::uint8_t>(r, c))
        return false;
      const float z = depth.at<float>(r, c);
      return z > 0 && z < d + o.placement.descent;
    };
    const double reach = o.placement.max_opening * px_per_m;
    const Eigen::Vector2d centre(p.x + 0.5, p.y + 0.5);
    for (int j = 0; j < o.angles; ++j) {
      const double angle = grasp::wrapAngle(-kPi / 2 + kPi * (j + offset) / o.angles);
      const Eigen::Vector2d dir = openingDirection(angle);
      double extent[2] = {0, 0};
      bool bounded = true;
      for (int s = 0; s < 2 && bounded; ++s) {
        const double sign = s == 0 ? 1.0 : -1.0;
        double t = 0;
        while (t < reach && occupied(centre + sign * t * dir)) t += 0.5;
        bounded = t < reach;
        extent[s] = t;
      }
      if (!bounded) continue;
      const double width = (extent[0] + extent[1]) / px_per_m;
      const double opening = width + 2 * o.margin;
      if (width < o.min_width || opening > o.placement.max_opening) continue;
      const double radius = std::max(2.0, 0.004 * px_per_m);
      const double contact_angle =
          std::max(edgeAngle(centre + extent[0] * dir, dir, radius, occupied),
                   edgeAngle(centre - extent[1] * dir, -dir, radius, occupied));
      if (o.antipodal_deg > 0 && contact_angle > o.antipodal_deg) continue;
      // Centred on the material along the closing line.
      const Eigen::Vector2d mid = centre + dir * (extent[0] - extent[1]) / 2;
      Candidate c;
      c.contact_angle_deg = contact_angle;
      c.rect.center = {mid.y() - 0.5, mid.x() - 0.5};
      c.rect.angle = angle;
      c.rect.opening = opening * px_per_m;
      c.depth = d;
      if (!trial::graspFromRect(c.rect, depth, camera, o.placement, c.grasp, o.aim())) continue;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace orangesim::dataset
