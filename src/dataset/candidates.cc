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

// Material the pads must enclose around a centre whose depth is `centre_depth`: on the object and
// nearer the camera than the TCP goes (the descent beyond the centre's surface).
class Material {
 public:
  Material(const cv::Mat& depth, const cv::Mat& mask, double centre_depth, double descent)
      : depth_(depth), mask_(mask), limit_(centre_depth + descent) {}
  bool operator()(const Eigen::Vector2d& q) const {
    const int c = int(std::floor(q.x())), r = int(std::floor(q.y()));
    if (r < 0 || c < 0 || r >= mask_.rows || c >= mask_.cols || !mask_.at<std::uint8_t>(r, c))
      return false;
    const float z = depth_.at<float>(r, c);
    return z > 0 && z < limit_;
  }

 private:
  const cv::Mat& depth_;
  const cv::Mat& mask_;
  double limit_;
};

// How far (px) the material runs from `centre` along `dir` and against it, searched in half
// pixels up to `reach` each way; unbounded where it runs on past that.
struct Extent {
  double ahead = 0, behind = 0;
  bool bounded = false;
};
// How far (px) the line from `from` along `dir` runs on material (or, `on` false, clear of it),
// searched in half pixels up to `limit`.
double runAlong(const Eigen::Vector2d& from, const Eigen::Vector2d& dir, double limit,
                const Material& material, bool on) {
  double t = 0;
  while (t < limit && material(from + t * dir) == on) t += 0.5;
  return t;
}

Extent extentAlong(const Eigen::Vector2d& centre, const Eigen::Vector2d& dir, double reach,
                   const Material& material) {
  Extent e;
  e.ahead = runAlong(centre, dir, reach, material, true);
  if (e.ahead >= reach) return e;
  e.behind = runAlong(centre, -dir, reach, material, true);
  e.bounded = e.behind < reach;
  return e;
}

// Whether the stroke can hold material `width_m` wide with the least margin on each side.
bool fitsStroke(double width_m, const CandidateOptions& o) {
  return width_m >= o.min_width && width_m + 2 * o.min_margin <= o.placement.max_opening;
}

}  // namespace

std::vector<cv::Point> graspableCentres(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera, const CandidateOptions& o) {
  constexpr int kStride = 2, kAngles = 8;
  std::vector<Eigen::Vector2d> dirs;
  for (int j = 0; j < kAngles; ++j) dirs.push_back(openingDirection(-kPi / 2 + kPi * j / kAngles));
  const double fx = camera.intrinsics().fx;
  std::vector<cv::Point> out;
  for (int r = 0; r < mask.rows; r += kStride)
    for (int c = 0; c < mask.cols; c += kStride) {
      if (!mask.at<std::uint8_t>(r, c)) continue;
      const double d = depthAt(depth, r, c);
      if (!(d > 0)) continue;
      const double px_per_m = fx / d;
      const Material material(depth, mask, d, o.placement.descent);
      const Eigen::Vector2d centre(c + 0.5, r + 0.5);
      for (const Eigen::Vector2d& dir : dirs) {
        const Extent e = extentAlong(centre, dir, o.placement.max_opening * px_per_m, material);
        if (e.bounded && fitsStroke((e.ahead + e.behind) / px_per_m, o)) {
          out.emplace_back(c, r);
          break;
        }
      }
    }
  return out;
}

std::vector<Candidate> sampleCandidates(const cv::Mat& depth, const cv::Mat& mask,
                                        const render::Camera& camera, const CandidateOptions& o,
                                        Rng& rng) {
  std::vector<cv::Point> centres;
  if (o.centres == CentreSampling::kGraspable)
    centres = graspableCentres(depth, mask, camera, o);
  else
    cv::findNonZero(mask, centres);
  std::vector<Candidate> out;
  if (centres.empty()) return out;
  const double fx = camera.intrinsics().fx;
  for (int k = 0; k < o.centers; ++k) {
    const cv::Point p = centres[std::size_t(uniformInt(rng, 0, int(centres.size()) - 1))];
    const double offset = uniform(rng, 0, 1);
    const double d = depthAt(depth, p.y, p.x);
    if (!(d > 0)) continue;
    const double px_per_m = fx / d;
    const Material material(depth, mask, d, o.placement.descent);
    const double reach = o.placement.max_opening * px_per_m;
    const Eigen::Vector2d centre(p.x + 0.5, p.y + 0.5);
    for (int j = 0; j < o.angles; ++j) {
      const double angle = grasp::wrapAngle(-kPi / 2 + kPi * (j + offset) / o.angles);
      const Eigen::Vector2d dir = openingDirection(angle);
      const Extent e = extentAlong(centre, dir, reach, material);
      if (!e.bounded) continue;
      const double width = (e.ahead + e.behind) / px_per_m;
      if (!fitsStroke(width, o)) continue;
      const double radius = std::max(2.0, 0.004 * px_per_m);
      const double contact_angle =
          std::max(edgeAngle(centre + e.ahead * dir, dir, radius, material),
                   edgeAngle(centre - e.behind * dir, -dir, radius, material));
      if (o.antipodal_deg > 0 && contact_angle > o.antipodal_deg) continue;
      // The margin, as far as the stroke goes and as the space seen beside the material leaves
      // room for a finger on each side (a mug's rim: the far wall inside it), at least the least.
      const double finger = o.finger_thickness * px_per_m;
      const double wanted = o.margin * px_per_m + finger;
      const double room =
          std::min(runAlong(centre + e.ahead * dir, dir, wanted, material, false),
                   runAlong(centre - e.behind * dir, -dir, wanted, material, false)) -
          finger;
      const double margin = std::max(o.min_margin, std::min(o.margin, room / px_per_m));
      // Centred on the material along the closing line.
      const Eigen::Vector2d mid = centre + dir * (e.ahead - e.behind) / 2;
      Candidate c;
      c.contact_angle_deg = contact_angle;
      c.rect.center = {mid.y() - 0.5, mid.x() - 0.5};
      c.rect.angle = angle;
      c.rect.opening = std::min(width + 2 * margin, o.placement.max_opening) * px_per_m;
      c.depth = d;
      if (!trial::graspFromRect(c.rect, depth, camera, o.placement, c.grasp, o.aim())) continue;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace orangesim::dataset
