// Scan conversion: an axis-aligned square covers exactly its integer points, a turned rectangle
// covers a span per row whatever the corners' winding, and clipping keeps what lies in the image.
#include "grasp/rasterize.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

long pixels(const std::vector<Span>& spans) {
  long n = 0;
  for (const Span& s : spans) n += s.col_last - s.col_first + 1;
  return n;
}

TEST(Rasterize, ASquareCoversItsIntegerPoints) {
  const Corners square{{{2, 3}, {2, 7}, {6, 7}, {6, 3}}};  // rows 2..6, columns 3..7
  std::vector<Span> spans;
  rasterizeConvex(square, spans);
  ASSERT_EQ(spans.size(), 5u);
  EXPECT_EQ(spans.front().row, 2);
  EXPECT_EQ(spans.front().col_first, 3);
  EXPECT_EQ(spans.front().col_last, 7);
  EXPECT_EQ(pixels(spans), 25);
  Corners reversed = square;
  std::reverse(reversed.begin(), reversed.end());
  std::vector<Span> again;
  rasterizeConvex(reversed, again);
  EXPECT_EQ(pixels(again), 25);  // any winding
}

TEST(Rasterize, ATurnedRectangleAndClipping) {
  GraspRect g;
  g.center = {10, 10};
  g.angle = 0.6;
  g.opening = 12;
  g.jaw = 4;
  std::vector<Span> spans;
  rasterizeConvex(g.corners(), spans);
  EXPECT_NEAR(double(pixels(spans)), 12.0 * 4.0, 12.0);  // about its area
  for (std::size_t i = 1; i < spans.size(); ++i) EXPECT_EQ(spans[i].row, spans[i - 1].row + 1);
  clipSpans(spans, 10, 10);  // keep rows and columns 0..9
  for (const Span& s : spans) {
    EXPECT_LT(s.row, 10);
    EXPECT_GE(s.col_first, 0);
    EXPECT_LE(s.col_last, 9);
  }
}

}  // namespace
}  // namespace orangesim::grasp
