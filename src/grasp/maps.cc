#include "grasp/maps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "core/error.h"

namespace orangesim::grasp {

JawChoice parseJawChoice(const std::string& name) {
  if (name == "smallest") return JawChoice::kSmallest;
  if (name == "largest") return JawChoice::kLargest;
  throw Error("use smallest or largest, not '" + name + "'");
}

std::string toString(JawChoice jaw) { return jaw == JawChoice::kSmallest ? "smallest" : "largest"; }

namespace {

// exp(-(u^2 + v^2) / 2) is above the 0.9 floor only inside this radius squared.
const double kSoftQualityRadius2 = 2.0 * std::log(1.0 / 0.9);

void ensure(cv::Mat& m, int size, float fill) {
  if (m.rows != size || m.cols != size || m.type() != CV_32F) m.create(size, size, CV_32F);
  m.setTo(fill);
}

void ensureBins(std::vector<cv::Mat>& v, int bins, int size, float fill) {
  v.resize(static_cast<std::size_t>(bins));
  for (auto& m : v) ensure(m, size, fill);
}

// The rows and columns a set of spans touched, so finishing passes skip the empty rest.
struct TouchedBox {
  int row0 = std::numeric_limits<int>::max(), row1 = -1;
  int col0 = std::numeric_limits<int>::max(), col1 = -1;
  void add(const Span& s) {
    row0 = std::min(row0, s.row);
    row1 = std::max(row1, s.row);
    col0 = std::min(col0, s.col_first);
    col1 = std::max(col1, s.col_last);
  }
};

// The angle maps are drawn into cos2 (angles in radians where `mask` is set); this turns them
// into cos 2phi and sin 2phi there. Elsewhere cos2 keeps its background of 1 and sin2 of 0.
void anglesToCosSin(const cv::Mat& mask, const TouchedBox& box, cv::Mat& cos2, cv::Mat& sin2) {
  for (int r = box.row0; r <= box.row1; ++r) {
    const float* m = mask.ptr<float>(r);
    float* c = cos2.ptr<float>(r);
    float* s = sin2.ptr<float>(r);
    for (int col = box.col0; col <= box.col1; ++col) {
      if (m[col] == 0.0f) continue;
      const float a = c[col];
      c[col] = std::cos(2.0f * a);
      s[col] = std::sin(2.0f * a);
    }
  }
}

}  // namespace

int angleBin(double angle, int bins) {
  constexpr double kEdgeToleranceDeg = 1e-9;
  const double deg = wrapAngle(angle) * 180.0 / kPi;
  const double x = bins * (deg + 90.0 + kEdgeToleranceDeg) / 180.0;
  return std::clamp(static_cast<int>(std::floor(x)), 0, bins - 1);
}

MapBuilder::MapBuilder(MapOptions options) : options_(options) {
  if (options_.size <= 0) throw Error("map size must be positive");
  if (options_.bins <= 0) throw Error("number of bins must be positive");
  if (options_.width_scale <= 0) throw Error("width scale must be positive");
  if (options_.shrink <= 0 || options_.shrink > 1) throw Error("shrink must be in (0, 1]");
}

std::vector<GraspRect> MapBuilder::uniqueGrasps(const std::vector<GraspRect>& rects) const {
  auto key = [&](std::size_t i) {
    const GraspRect& g = rects[i];
    return std::make_tuple(g.center.row, g.center.col, g.angle, g.opening);
  };
  std::vector<std::size_t> order(rects.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return key(a) < key(b); });

  // first index of each group -> chosen jaw
  std::vector<std::pair<std::size_t, double>> groups;
  for (std::size_t k = 0; k < order.size();) {
    std::size_t end = k;
    double jaw = rects[order[k]].jaw;
    std::size_t first = order[k];
    while (end < order.size() && key(order[end]) == key(order[k])) {
      const double j = rects[order[end]].jaw;
      jaw = options_.jaw == JawChoice::kSmallest ? std::min(jaw, j) : std::max(jaw, j);
      first = std::min(first, order[end]);
      ++end;
    }
    groups.emplace_back(first, jaw);
    k = end;
  }
  std::sort(groups.begin(), groups.end());
  std::vector<GraspRect> out;
  out.reserve(groups.size());
  for (const auto& [index, jaw] : groups) {
    GraspRect g = rects[index];
    g.jaw = jaw;
    out.push_back(g);
  }
  return out;
}

void MapBuilder::shrunkenBox(const GraspRect& g, int& row0, int& row1, int& col0, int& col1) {
  GraspRect box = g;
  box.opening *= options_.shrink;
  rasterizeConvex(box.corners(), spans_);
  row0 = col0 = 0;
  row1 = col1 = -1;
  if (!spans_.empty()) {
    row0 = spans_.front().row;
    row1 = spans_.back().row;
    col0 = spans_.front().col_first;
    col1 = spans_.front().col_last;
    for (const Span& s : spans_) {
      col0 = std::min(col0, s.col_first);
      col1 = std::max(col1, s.col_last);
    }
  }
  clipSpans(spans_, options_.size, options_.size);
}

void MapBuilder::buildOrange(const std::vector<GraspRect>& rects, OrangeMaps& maps) {
  const int n = options_.bins, size = options_.size;
  ensureBins(maps.quality, n, size, 0.0f);
  ensureBins(maps.cos2, n, size, 1.0f);
  ensureBins(maps.sin2, n, size, 0.0f);
  ensureBins(maps.width, n, size, 0.0f);
  ensureBins(maps.occupancy, n, size, 0.0f);
  ensure(maps.graspability, size, 0.0f);
  std::vector<TouchedBox> touched(static_cast<std::size_t>(n));

  for (GraspRect g : uniqueGrasps(rects)) {
    if (options_.compat_truncate_corners) g = withTruncatedCorners(g);
    const int b = angleBin(g.angle, n);
    const float angle = static_cast<float>(wrapAngle(g.angle));
    const float width =
        static_cast<float>(std::clamp(g.opening, 0.0, options_.width_scale) / options_.width_scale);
    int row0, row1, col0, col1;
    shrunkenBox(g, row0, row1, col0, col1);
    const double du = col1 > col0 ? 2.0 / (col1 - col0) : 0.0;
    const double dv = row1 > row0 ? 2.0 / (row1 - row0) : 0.0;
    for (const Span& s : spans_) {
      touched[static_cast<std::size_t>(b)].add(s);
      float* q = maps.quality[b].ptr<float>(s.row);
      float* a = maps.cos2[b].ptr<float>(s.row);  // angles until anglesToCosSin
      float* w = maps.width[b].ptr<float>(s.row);
      float* o = maps.occupancy[b].ptr<float>(s.row);
      float* gamma = maps.graspability.ptr<float>(s.row);
      const double v = row1 > row0 ? -1.0 + (s.row - row0) * dv : 0.0;
      for (int c = s.col_first; c <= s.col_last; ++c) {
        float quality = 1.0f;
        if (options_.soft_quality) {
          const double u = col1 > col0 ? -1.0 + (c - col0) * du : 0.0;
          const double r2 = u * u + v * v;
          quality = r2 < kSoftQualityRadius2 ? static_cast<float>(std::exp(-r2 / 2)) : 0.9f;
        }
        q[c] = std::max(q[c], quality);
        const bool empty = o[c] == 0.0f || (options_.compat_zero_angle_is_empty && a[c] == 0.0f);
        if (empty || angle < a[c]) a[c] = angle;
        w[c] = std::max(w[c], width);
        o[c] = 1.0f;
        gamma[c] = 1.0f;
      }
    }
  }
  for (int b = 0; b < n; ++b) {
    anglesToCosSin(maps.occupancy[b], touched[static_cast<std::size_t>(b)], maps.cos2[b],
                   maps.sin2[b]);
  }
}

void MapBuilder::buildGgcnn(const std::vector<GraspRect>& rects, GgcnnMaps& maps) {
  const int size = options_.size;
  ensure(maps.quality, size, 0.0f);
  ensure(maps.cos2, size, 1.0f);
  ensure(maps.sin2, size, 0.0f);
  ensure(maps.width, size, 0.0f);

  for (GraspRect g : rects) {
    if (options_.compat_truncate_corners) {
      // GG-CNN's GraspRectangle.center is the corners' mean cast to int: its boxes are drawn
      // around that.
      g = withTruncatedCorners(g);
      g.center = {std::trunc(g.center.row), std::trunc(g.center.col)};
    }
    // A later box overwrites, so each pixel's cos and sin are its last box's, taken in double
    // from the double angle (as GG-CNN's numpy does: at +-90 degrees a float angle would give
    // sin(2a) the other sign, and the angle decoded from it the other end of the range).
    const double angle = wrapAngle(g.angle);
    const float cos2 = static_cast<float>(std::cos(2.0 * angle));
    const float sin2 = static_cast<float>(std::sin(2.0 * angle));
    const float width =
        static_cast<float>(std::clamp(g.opening, 0.0, options_.width_scale) / options_.width_scale);
    int row0, row1, col0, col1;
    shrunkenBox(g, row0, row1, col0, col1);
    for (const Span& s : spans_) {
      float* q = maps.quality.ptr<float>(s.row);
      float* c2 = maps.cos2.ptr<float>(s.row);
      float* s2 = maps.sin2.ptr<float>(s.row);
      float* w = maps.width.ptr<float>(s.row);
      for (int c = s.col_first; c <= s.col_last; ++c) {
        q[c] = 1.0f;
        c2[c] = cos2;
        s2[c] = sin2;
        w[c] = width;
      }
    }
  }
}

}  // namespace orangesim::grasp
