// grasp: scan conversion of convex polygons into pixel spans, shared by the map builders and the
// rasterised IoU, so both agree on which pixels a rectangle covers.
#pragma once

#include <vector>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

// The pixels [col_first, col_last] of one row (inclusive).
struct Span {
  int row;
  int col_first;
  int col_last;
};

// Appends to `spans` (cleared first) one span per row for the integer pixels (row, col) that lie
// inside or on the convex polygon `corners` (any winding). Not clipped to an image: rows and
// columns may be negative or past the edge; see clipSpans().
void rasterizeConvex(const Corners& corners, std::vector<Span>& spans);

// Clips spans in place to an image of rows x cols, dropping spans that fall outside.
void clipSpans(std::vector<Span>& spans, int rows, int cols);

}  // namespace orangesim::grasp
