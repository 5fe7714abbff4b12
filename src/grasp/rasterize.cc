#include "grasp/rasterize.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orangesim::grasp {
namespace {
// Pixels within this distance of an edge count as inside, so a rectangle whose edges fall
// exactly on pixel centres covers them whatever the rounding of its corners.
constexpr double kEdgeTolerance = 1e-9;
}  // namespace

void rasterizeConvex(const Corners& p, std::vector<Span>& spans) {
  spans.clear();
  double min_row = p[0].row, max_row = p[0].row;
  for (const auto& q : p) {
    min_row = std::min(min_row, q.row);
    max_row = std::max(max_row, q.row);
  }
  if (!std::isfinite(min_row) || !std::isfinite(max_row)) return;
  const int first = static_cast<int>(std::ceil(min_row - kEdgeTolerance));
  const int last = static_cast<int>(std::floor(max_row + kEdgeTolerance));
  for (int r = first; r <= last; ++r) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (int i = 0; i < 4; ++i) {
      const ImagePoint& a = p[i];
      const ImagePoint& b = p[(i + 1) % 4];
      const double r0 = std::min(a.row, b.row), r1 = std::max(a.row, b.row);
      if (r < r0 - kEdgeTolerance || r > r1 + kEdgeTolerance) continue;
      if (r1 - r0 < 1e-12) {
        lo = std::min({lo, a.col, b.col});
        hi = std::max({hi, a.col, b.col});
        continue;
      }
      const double t = std::clamp((r - a.row) / (b.row - a.row), 0.0, 1.0);
      const double c = a.col + t * (b.col - a.col);
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    const int c0 = static_cast<int>(std::ceil(lo - kEdgeTolerance));
    const int c1 = static_cast<int>(std::floor(hi + kEdgeTolerance));
    if (c0 <= c1) spans.push_back({r, c0, c1});
  }
}

void clipSpans(std::vector<Span>& spans, int rows, int cols) {
  std::size_t kept = 0;
  for (const Span& s : spans) {
    if (s.row < 0 || s.row >= rows) continue;
    Span c{s.row, std::max(s.col_first, 0), std::min(s.col_last, cols - 1)};
    if (c.col_first <= c.col_last) spans[kept++] = c;
  }
  spans.resize(kept);
}

}  // namespace orangesim::grasp
