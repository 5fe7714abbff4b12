#include "grasp/metric.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "grasp/rasterize.h"

namespace orangesim::grasp {
namespace {

using Polygon = std::vector<ImagePoint>;

// Shoelace formula; positive for one winding, negative for the other.
double signedArea(const Polygon& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ImagePoint& u = p[i];
    const ImagePoint& v = p[(i + 1) % p.size()];
    a += u.col * v.row - v.col * u.row;
  }
  return a / 2;
}

Polygon oriented(const Corners& c) {
  Polygon p(c.begin(), c.end());
  if (signedArea(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

// Which side of the directed line a->b the point p lies (>0: left in (col, row) axes).
double side(const ImagePoint& a, const ImagePoint& b, const ImagePoint& p) {
  return (b.col - a.col) * (p.row - a.row) - (b.row - a.row) * (p.col - a.col);
}

// Sutherland-Hodgman: clip convex `subject` by every edge of convex `clip` (same winding).
Polygon clipConvex(Polygon subject, const Polygon& clip) {
  for (std::size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const ImagePoint& a = clip[i];
    const ImagePoint& b = clip[(i + 1) % clip.size()];
    Polygon out;
    for (std::size_t j = 0; j < subject.size(); ++j) {
      const ImagePoint& p = subject[j];
      const ImagePoint& q = subject[(j + 1) % subject.size()];
      const double sp = side(a, b, p), sq = side(a, b, q);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) {
        const double t = sp / (sp - sq);
        out.push_back({p.row + t * (q.row - p.row), p.col + t * (q.col - p.col)});
      }
    }
    subject = std::move(out);
  }
  return subject;
}

}  // namespace

double iouExact(const GraspRect& a, const GraspRect& b) {
  const double area_a = a.opening * a.jaw, area_b = b.opening * b.jaw;
  if (area_a <= 0 || area_b <= 0) return 0.0;
  // Rectangles whose centres are further apart than their half-diagonals cannot overlap.
  const double reach = 0.5 * (std::hypot(a.opening, a.jaw) + std::hypot(b.opening, b.jaw));
  if (std::hypot(a.center.row - b.center.row, a.center.col - b.center.col) >= reach) return 0.0;
  const double inter =
      std::abs(signedArea(clipConvex(oriented(a.corners()), oriented(b.corners()))));
  const double uni = area_a + area_b - inter;
  return uni > 0 ? inter / uni : 0.0;
}

double iouRaster(const GraspRect& a, const GraspRect& b) {
  return iouRaster(a.corners(), b.corners());
}

double iouRaster(const Corners& a, const Corners& b) {
  std::vector<Span> sa, sb;
  rasterizeConvex(a, sa);
  rasterizeConvex(b, sb);
  const int kNoLimit = 1 << 30;
  clipSpans(sa, kNoLimit, kNoLimit);
  clipSpans(sb, kNoLimit, kNoLimit);
  long count_a = 0, count_b = 0, inter = 0;
  std::map<int, Span> rows_b;
  for (const Span& s : sb) {
    rows_b[s.row] = s;
    count_b += s.col_last - s.col_first + 1;
  }
  for (const Span& s : sa) {
    count_a += s.col_last - s.col_first + 1;
    auto it = rows_b.find(s.row);
    if (it == rows_b.end()) continue;
    const int lo = std::max(s.col_first, it->second.col_first);
    const int hi = std::min(s.col_last, it->second.col_last);
    if (hi >= lo) inter += hi - lo + 1;
  }
  const long uni = count_a + count_b - inter;
  return uni > 0 ? double(inter) / double(uni) : 0.0;
}

Match bestMatch(const GraspRect& prediction, const std::vector<GraspRect>& truth,
                const MatchOptions& options) {
  Match m;
  m.angle_diff = truth.empty() ? 0.0 : kPi;
  double closest_angle = kPi;
  // GG-CNN truncates the corners of the ground truth it loads (GraspRectangle.rotate/zoom cast
  // to int), never those of a prediction, and rasterises those corners themselves (a
  // quadrilateral, not the rectangle through them).
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool truncate = options.compat_truncate_corners;
    const Corners truncated = truncate ? truncatedCorners(truth[i]) : Corners{};
    const GraspRect gt = truncate ? GraspRect::fromCorners(truncated) : truth[i];
    const double diff = angleDifference(prediction.angle, gt.angle);
    closest_angle = std::min(closest_angle, diff);
    if (diff > options.max_angle) continue;
    const double iou = options.iou == IouMethod::kExact
                           ? iouExact(prediction, gt)
                           : iouRaster(prediction.corners(), truncate ? truncated : gt.corners());
    if (m.index < 0 || iou > m.best_iou) {
      m.best_iou = iou;
      m.angle_diff = diff;
      m.index = static_cast<int>(i);
    }
  }
  if (m.index < 0 && !truth.empty()) m.angle_diff = closest_angle;
  return m;
}

bool isHit(double iou, double threshold, HitRule rule) {
  switch (rule) {
    case HitRule::kStrict:
      return iou > threshold;
    case HitRule::kInclusive:
      return iou >= threshold;
    case HitRule::kOrangeFloor:
      return std::floor(100.0 * iou) >= std::round(100.0 * threshold);
  }
  return false;
}

void Accuracy::add(double best_iou, HitRule rule) {
  ++images;
  for (std::size_t i = 0; i < kThresholds.size(); ++i)
    hits[i] += isHit(best_iou, kThresholds[i], rule);
}

}  // namespace orangesim::grasp
