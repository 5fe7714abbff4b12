#include "trial/placement.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Eigenvalues>

#include "trial/detail_depth_probes.h"

namespace orangesim::trial {

using internal::highestNear;
using internal::highestSeen;
using internal::topMiddle;

Eigen::Vector2d openingDirection(double angle) {
  return Eigen::Vector2d(std::cos(angle), -std::sin(angle));
}

namespace {
const std::pair<ApproachAxis, const char*> kApproachNames[] = {
    {ApproachAxis::kOpticalAxis, "axis"},     {ApproachAxis::kRay, "ray"},
    {ApproachAxis::kSurfaceNormal, "normal"}, {ApproachAxis::kSide, "side"},
    {ApproachAxis::kVertical, "vertical"},    {ApproachAxis::kLevel, "level"}};
}  // namespace

std::string toString(ApproachAxis approach) {
  for (const auto& [a, name] : kApproachNames)
    if (a == approach) return name;
  return "?";
}

std::optional<ApproachAxis> approachAxisNamed(const std::string& name) {
  for (const auto& [a, n] : kApproachNames)
    if (name == n) return a;
  return std::nullopt;
}

float depthAt(const cv::Mat& depth, int row, int col) {
  if (row < 0 || col < 0 || row >= depth.rows || col >= depth.cols) return 0;
  return depth.at<float>(row, col);
}

double centreDepth(const cv::Mat& depth, double row, double col) {
  std::vector<float> values;
  const int r0 = int(std::lround(row)), c0 = int(std::lround(col));
  for (int r = r0 - 2; r <= r0 + 2; ++r)
    for (int c = c0 - 2; c <= c0 + 2; ++c) {
      const float d = depthAt(depth, r, c);
      if (d > 0 && std::isfinite(d)) values.push_back(d);
    }
  if (values.empty()) return 0;
  std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
  return values[values.size() / 2];
}

namespace {

// The rectangle's opening in metres at `depth`, widened by the placement's margin on each side
// and kept within the stroke.
double metricOpening(const grasp::GraspRect& rect, double depth, const render::Camera& camera,
                     const PlacementOptions& o, const GraspPlacement& placement) {
  return std::clamp(rect.opening * depth / camera.intrinsics().fx + 2 * placement.opening_margin,
                    0.0, o.max_opening);
}

// The gripper-convention TCP pose: x along the approach, y along the closing.
Pose tcpPose(const Eigen::Vector3d& approach, const Eigen::Vector3d& closing,
             const Eigen::Vector3d& position) {
  Pose p = Pose::Identity();
  p.linear().col(0) = approach;
  p.linear().col(1) = closing;
  p.linear().col(2) = approach.cross(closing);
  p.translation() = position;
  return p;
}

// `tcp` moved back along `approach` (when it points down) so that the pads' lowest tip corner
// (10 mm pads outside the opening, pad_width across) stays `plane_clearance` above the floor.
Eigen::Vector3d tipsAboveFloor(Eigen::Vector3d tcp, const Eigen::Vector3d& approach,
                               const Eigen::Vector3d& closing, double opening,
                               const PlacementOptions& o, const GraspPlacement& placement) {
  const Eigen::Vector3d across = approach.cross(closing);
  double lowest = 1e300;
  for (double side : {-1.0, 1.0})
    for (double edge : {-0.5, 0.5})
      lowest =
          std::min(lowest, (tcp + o.pad_reach * approach + side * (opening / 2 + 0.01) * closing +
                            edge * o.pad_width * across)
                               .z());
  const double clearance = placement.floor_z + o.plane_clearance;
  if (lowest < clearance && approach.z() < -1e-6)
    tcp -= approach * ((clearance - lowest) / -approach.z());
  return tcp;
}

// The unit normal, towards the camera, of the surface seen within `radius` m of the centre
// pixel (points within 2 cm of its depth, so that a silhouette's background is left out); the
// zero vector when fewer than 12 points are seen.
Eigen::Vector3d surfaceNormal(const cv::Mat& depth, const render::Camera& camera, double row,
                              double col, double d, double radius) {
  const double px = radius * camera.intrinsics().fx / d;
  const int reach = std::max(2, int(std::ceil(px)));
  const int r0 = int(std::lround(row)), c0 = int(std::lround(col));
  std::vector<Eigen::Vector3d> points;
  for (int r = r0 - reach; r <= r0 + reach; ++r)
    for (int c = c0 - reach; c <= c0 + reach; ++c) {
      if ((r - r0) * (r - r0) + (c - c0) * (c - c0) > px * px) continue;
      const float z = depthAt(depth, r, c);
      if (!(z > 0) || !std::isfinite(z) || std::abs(z - d) > 0.02) continue;
      points.push_back(camera.deproject(c + 0.5, r + 0.5, z));
    }
  if (points.size() < 12) return Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p / double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Vector3d n = eig.eigenvectors().col(0);  // the smallest spread
  if (n.dot(camera.worldFromOptical().translation() - mean) < 0) n = -n;
  return n;
}

// The level segment the rectangle spans through `surface`: its ends where their rays meet the
// level plane through the surface point give the closing direction and the opening (widened by
// the margin, within the stroke). false when a ray runs level or away from that plane.
bool levelSpan(const grasp::GraspRect& rect, const render::Camera& camera,
               const Eigen::Vector3d& surface, const PlacementOptions& o,
               const GraspPlacement& placement, Eigen::Vector3d& closing, double& opening) {
  const Eigen::Vector2d dir = openingDirection(rect.angle);
  const Eigen::Vector3d eye = camera.worldFromOptical().translation();
  Eigen::Vector3d ends[2];
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector2d px = Eigen::Vector2d(rect.center.col + 0.5, rect.center.row + 0.5) +
                               (s == 0 ? 0.5 : -0.5) * rect.opening * dir;
    const Eigen::Vector3d ray = camera.deproject(px.x(), px.y(), 1.0) - eye;
    if (std::abs(ray.z()) < 1e-9) return false;
    const double t = (surface.z() - eye.z()) / ray.z();
    if (!(t > 0)) return false;
    ends[s] = eye + t * ray;
  }
  const Eigen::Vector3d span = ends[0] - ends[1];
  const double width = span.norm();
  if (width < 1e-6) return false;
  closing = span / width;
  opening = std::clamp(width + 2 * placement.opening_margin, 0.0, o.max_opening);
  return true;
}

// kVertical: the TCP goes `descent` below the surface point, less where the material seen under
// the pads or the floor would stop them first.
bool verticalGrasp(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                   const PlacementOptions& o, const GraspPlacement& placement,
                   const Eigen::Vector3d& surface, PlacedGrasp& out) {
  Eigen::Vector3d closing;
  if (!levelSpan(rect, camera, surface, o, placement, closing, out.opening)) return false;
  const Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  double tcp_z = surface.z() - o.descent;
  const Eigen::Vector3d across = approach.cross(closing);
  for (double side : {-1.0, 1.0})
    for (double along = -0.01; along <= 0.0101; along += 0.005) {
      const Eigen::Vector3d pad =
          surface + side * (out.opening / 2 + 0.005) * closing + along * across;
      const double under = highestSeen(depth, camera, pad, 0.004, -1e300);
      tcp_z = std::max(tcp_z, under + o.plane_clearance + o.pad_reach);
    }
  // The pads' tips (10 mm pads outside the opening) stay above the floor.
  tcp_z = std::max(tcp_z, placement.floor_z + o.plane_clearance + o.pad_reach);
  if (tcp_z - o.pad_reach > surface.z() - 0.01) return false;  // not 1 cm down the material
  out.tcp = tcpPose(approach, closing, Eigen::Vector3d(surface.x(), surface.y(), tcp_z));
  return true;
}

// How far along `approach` past the surface point (m, at most `descent`) the TCP may go before
// a pad's tip comes within `plane_clearance` of what the depth image shows in its path: each
// pad's tip (three points across its 2 cm) is marched in 2 mm steps from the surface's level
// until it enters the skin of a seen surface (up to 1 cm behind it). What lies deeper is hidden
// from the camera and taken as free: the trial finds out.
double padTravel(const cv::Mat& depth, const render::Camera& camera, const PlacementOptions& o,
                 const Eigen::Vector3d& surface, const Eigen::Vector3d& approach,
                 const Eigen::Vector3d& closing, double opening) {
  const Eigen::Vector3d across = approach.cross(closing);
  double travel = o.descent;
  for (double side : {-1.0, 1.0})
    for (double along = -0.01; along <= 0.0101; along += 0.01) {
      const Eigen::Vector3d tip = surface + side * (opening / 2 + 0.005) * closing +
                                  along * across + (o.pad_reach + o.plane_clearance) * approach;
      for (double t = -o.pad_reach; t <= travel; t += 0.002) {
        const Eigen::Vector3d uv = camera.project(tip + t * approach);
        if (uv.z() <= 0) continue;
        const float seen = depthAt(depth, int(std::floor(uv.y())), int(std::floor(uv.x())));
        if (seen > 0 && uv.z() >= seen && uv.z() <= seen + 0.01) {
          travel = t - 0.002;
          break;
        }
      }
    }
  return travel;
}

// kLevel: the closing level (levelSpan), the approach the optical axis turned about the closing
// line's normal as little as that needs.
bool levelGrasp(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                const PlacementOptions& o, const GraspPlacement& placement,
                const Eigen::Vector3d& surface, PlacedGrasp& out) {
  Eigen::Vector3d closing;
  if (!levelSpan(rect, camera, surface, o, placement, closing, out.opening)) return false;
  const Eigen::Vector3d axis = camera.worldFromOptical().rotation().col(2);
  const Eigen::Vector3d approach = (axis - axis.dot(closing) * closing).normalized();
  const double travel = padTravel(depth, camera, o, surface, approach, closing, out.opening);
  if (travel < 0.01 - o.pad_reach) return false;  // the pads would not reach 1 cm down
  const Eigen::Vector3d tcp =
      tipsAboveFloor(surface + travel * approach, approach, closing, out.opening, o, placement);
  out.tcp = tcpPose(approach, closing, tcp);
  return true;
}

// How far along `direction` from `start` a line first comes within 3 mm of what the depth image
// shows, or behind it, marched in 2 mm steps up to 0.6 m and only while it stays above `lowest`
// (m, world z); nullopt when it reaches nothing.
std::optional<double> reachAlong(const Eigen::Vector3d& start, const Eigen::Vector3d& direction,
                                 const cv::Mat& depth, const render::Camera& camera,
                                 double lowest) {
  const Pose optical_from_world = camera.worldFromOptical().inverse();
  for (double t = 0; t < 0.6; t += 0.002) {
    const Eigen::Vector3d q = start + t * direction;
    if (q.z() < lowest) return std::nullopt;
    const Eigen::Vector3d uv = camera.project(q);
    if (uv.z() <= 0) continue;
    const float seen = depthAt(depth, int(std::floor(uv.y())), int(std::floor(uv.x())));
    if (seen > 0 && (optical_from_world * q).z() >= seen - 0.003) return t;
  }
  return std::nullopt;
}

// side_centring: the wrap's line moved sideways (along `closing`) to the middle of the object
// at its height: of the run of parallel lines, 4 mm apart and up to 12 cm either way, that meet
// something above the table next to the proposal's own line, within 6 cm of where that one does
// (further on, a line passes into the space hidden behind the object, which the depth image
// cannot tell from the object). A side wrap closes across the object, so off its middle the
// fingers meet it on one side only.
Eigen::Vector3d centredStart(const Eigen::Vector3d& start, const Eigen::Vector3d& approach,
                             const Eigen::Vector3d& closing, const cv::Mat& depth,
                             const render::Camera& camera, double floor_z) {
  const double step = 0.004, reach = 0.12, lowest = floor_z + 0.01, window = 0.06;
  const std::optional<double> own = reachAlong(start, approach, depth, camera, lowest);
  if (!own) return start;
  auto meets = [&](double u) {
    const std::optional<double> t =
        reachAlong(start + u * closing, approach, depth, camera, lowest);
    return t && *t < *own + window;
  };
  double lo = 0, hi = 0;
  while (lo > -reach && meets(lo - step)) lo -= step;
  while (hi < reach && meets(hi + step)) hi += step;
  return start + 0.5 * (lo + hi) * closing;
}

// kSide: from the surface point seen at the centre, a level line at side_height of the object's
// height there (pitched down for low objects, or from above), marched towards the object in 2 mm
// steps until it passes behind the surface the depth image shows: the object's front at that
// height.
bool sideGrasp(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
               const PlacementOptions& o, const GraspPlacement& placement,
               const Eigen::Vector3d& surface, const Eigen::Vector3d& ray, PlacedGrasp& out) {
  Eigen::Vector3d approach(ray.x(), ray.y(), 0);
  if (approach.norm() < 1e-6) return false;  // looking straight down: no side to come from
  approach.normalize();
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitZ().cross(approach);
  // Too low to wrap level at half its height (the highest point seen within 5 cm under twice the
  // clearance): the wrap pitches down, the palm's lower edge and the forearm swing up off the
  // table, so the TCP may come lower.
  const double wanted = placement.side_height * (surface.z() - placement.floor_z);
  double clearance = placement.side_clearance;
  const bool low = (placement.low_pitch > 0 || placement.low_from_above) &&
                   highestNear(depth, camera, surface, 0.05) - placement.floor_z < 2 * clearance;
  if (low && placement.low_from_above)
    return verticalGrasp(
        rect, depth, camera, o, placement,
        placement.side_centring ? topMiddle(depth, camera, surface, 0.05, 0.01) : surface, out);
  if (low) {
    approach = std::cos(placement.low_pitch) * approach -
               std::sin(placement.low_pitch) * Eigen::Vector3d::UnitZ();
    clearance = placement.low_clearance;
  }
  const double height = std::max(wanted, clearance);
  Eigen::Vector3d start =
      Eigen::Vector3d(surface.x(), surface.y(), placement.floor_z + height) - 0.3 * approach;
  if (placement.side_centring)
    start = centredStart(start, approach, closing, depth, camera, placement.floor_z);
  const std::optional<double> t = reachAlong(start, approach, depth, camera, -1e9);
  if (!t) return false;
  const Eigen::Vector3d front = start + *t * approach;
  const Pose optical_from_world = camera.worldFromOptical().inverse();
  out.opening = metricOpening(rect, (optical_from_world * front).z(), camera, o, placement);
  out.tcp = tcpPose(approach, closing, front + o.descent * approach);
  return true;
}

}  // namespace

Eigen::Vector3d centrePoint(const grasp::GraspRect& rect, const render::Camera& camera, double d) {
  // Pixel (c, r) has its centre at (c + 0.5, r + 0.5) in the camera's image coordinates.
  return camera.deproject(rect.center.col + 0.5, rect.center.row + 0.5, d);
}

bool graspFromRect(const grasp::GraspRect& rect, const cv::Mat& depth, const render::Camera& camera,
                   const PlacementOptions& o, PlacedGrasp& out, const GraspPlacement& placement) {
  const double d = centreDepth(depth, rect.center.row, rect.center.col);
  if (d <= 0) return false;
  const render::CameraIntrinsics& k = camera.intrinsics();
  const Eigen::Matrix3d r = camera.worldFromOptical().rotation();
  const Eigen::Vector3d surface = centrePoint(rect, camera, d);
  // Along the ray, the depths below measured along the optical axis are short by the cosine of
  // the ray's angle to it: under 1 % within 8 degrees of the image centre.
  const Eigen::Vector3d ray = (surface - camera.worldFromOptical().translation()).normalized();
  if (placement.approach == ApproachAxis::kSide)
    return sideGrasp(rect, depth, camera, o, placement, surface, ray, out);
  if (placement.approach == ApproachAxis::kVertical)
    return verticalGrasp(rect, depth, camera, o, placement, surface, out);
  if (placement.approach == ApproachAxis::kLevel)
    return levelGrasp(rect, depth, camera, o, placement, surface, out);
  Eigen::Vector3d approach = r.col(2);
  if (placement.approach == ApproachAxis::kRay) approach = ray;
  if (placement.approach == ApproachAxis::kSurfaceNormal) {
    const Eigen::Vector3d n =
        surfaceNormal(depth, camera, rect.center.row, rect.center.col, d, 0.015);
    approach = n.isZero() ? ray : Eigen::Vector3d(-n);
  }
  const Eigen::Vector2d dir = openingDirection(rect.angle);
  Eigen::Vector3d closing = r * Eigen::Vector3d(dir.x(), dir.y(), 0);
  closing = (closing - closing.dot(approach) * approach).normalized();
  out.opening = metricOpening(rect, d, camera, o, placement);
  // The pads come down beside the material: where they land, the depth image says how far they
  // can go before they meet something (a mug's floor, the plane inside a torus). The TCP stops
  // so that their tips stay `plane_clearance` short of it; a grasp whose pads would then not
  // reach 1 cm down the material is hopeless.
  double descent = o.descent;
  const double px_per_m = k.fx / d;
  const Eigen::Vector2d centre(rect.center.col, rect.center.row);
  const Eigen::Vector2d across(-dir.y(), dir.x());
  for (double side : {-1.0, 1.0}) {
    const Eigen::Vector2d pad = centre + side * (out.opening / 2 + 0.005) * px_per_m * dir;
    for (double along = -0.01; along <= 0.0101; along += 0.005) {
      const Eigen::Vector2d q = pad + along * px_per_m * across;
      const float below = depthAt(depth, int(std::lround(q.y())), int(std::lround(q.x())));
      if (below > 0) descent = std::min(descent, below - o.plane_clearance - o.pad_reach - d);
    }
  }
  if (descent < 0.01 - o.pad_reach) return false;
  const Eigen::Vector3d tcp =
      tipsAboveFloor(surface + descent * approach, approach, closing, out.opening, o, placement);
  out.tcp = tcpPose(approach, closing, tcp);
  return true;
}

}  // namespace orangesim::trial
