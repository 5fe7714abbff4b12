#include "orange/preprocess.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "grasp/cornell.h"

namespace orangesim::orange {

namespace {

// The valid depths of `m` (finite, above 0).
std::vector<float> validDepths(const cv::Mat& m) {
  std::vector<float> out;
  for (int r = 0; r < m.rows; ++r) {
    const float* p = m.ptr<float>(r);
    for (int c = 0; c < m.cols; ++c)
      if (std::isfinite(p[c]) && p[c] > 0) out.push_back(p[c]);
  }
  return out;
}

// The crop x crop square centred on the image's centre, reaching past its edges (repeated
// outwards), and its view.
cv::Mat paddedSquare(const cv::Mat& depth, int size, int crop, grasp::ImageView& view) {
  const int left = int(std::floor((depth.cols - crop) / 2.0));
  const int top = int(std::floor((depth.rows - crop) / 2.0));
  view.left = left;
  view.top = top;
  view.scale = double(size) / crop;
  view.size = size;
  const cv::Rect inside = cv::Rect(left, top, crop, crop) & cv::Rect(0, 0, depth.cols, depth.rows);
  cv::Mat square;
  cv::copyMakeBorder(depth(inside), square, inside.y - top, top + crop - inside.br().y,
                     inside.x - left, left + crop - inside.br().x, cv::BORDER_REPLICATE);
  return square;
}

}  // namespace

bool cropSeesDepth(const cv::Mat& depth, int crop) {
  if (depth.empty() || depth.type() != CV_32F) return true;
  const int side = std::min(depth.rows, depth.cols);
  if (crop == 0) crop = side;
  if (crop < 1 || crop > 4 * side) return true;
  if (crop > side) {  // the square reaches past the image: what of the image it holds
    const cv::Rect square((depth.cols - crop) / 2, (depth.rows - crop) / 2, crop, crop);
    return !validDepths(depth(square & cv::Rect(0, 0, depth.cols, depth.rows))).empty();
  }
  const grasp::ImageView view = grasp::ImageView::fit(
      depth.size(), 8, crop, grasp::ImagePoint{depth.rows / 2.0, depth.cols / 2.0});
  const cv::Mat square = depth(cv::Rect(int(view.left), int(view.top), crop, crop));
  for (int r = 0; r < square.rows; ++r) {
    const float* p = square.ptr<float>(r);
    for (int c = 0; c < square.cols; ++c)
      if (std::isfinite(p[c]) && p[c] > 0) return true;
  }
  return false;
}

int metricCrop(const cv::Mat& depth, double extent, double fx) {
  if (!(fx > 0) || !std::isfinite(fx))
    throw Error("a metric crop needs the camera's focal length (fx in pixels), not " +
                std::to_string(fx));
  if (depth.empty() || depth.type() != CV_32F) throw Error("depth image: need one float channel");
  const int side = std::max(5, std::min(depth.rows, depth.cols) / 8);
  const cv::Rect middle((depth.cols - side) / 2, (depth.rows - side) / 2, side, side);
  std::vector<float> d = validDepths(depth(middle & cv::Rect(0, 0, depth.cols, depth.rows)));
  if (d.empty()) d = validDepths(depth);
  if (d.empty()) throw Error("depth image: no pixel has a depth");
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  return std::max(8, 2 * int(std::lround(extent * fx / d[d.size() / 2] / 2)));
}

NetworkInput prepareDepth(const cv::Mat& depth, int size, int crop) {
  if (depth.empty() || depth.type() != CV_32F || depth.channels() != 1)
    throw Error(
        "depth image: need one float channel in metres, got " +
        (depth.empty() ? std::string("an empty image") : "type " + std::to_string(depth.type())));
  if (size < 8) throw Error("network input size must be at least 8, not " + std::to_string(size));
  const int side = std::min(depth.rows, depth.cols);
  if (crop == 0) crop = side;
  if (crop < 1 || crop > 4 * side)
    throw Error("crop of " + std::to_string(crop) + " px does not fit the " +
                std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
                " depth image (at most 4 times its shorter side)");
  NetworkInput in;
  cv::Mat square;
  if (crop <= side) {
    in.view = grasp::ImageView::fit(depth.size(), size, crop,
                                    grasp::ImagePoint{depth.rows / 2.0, depth.cols / 2.0});
    const cv::Rect roi(int(in.view.left), int(in.view.top), crop, crop);
    square = depth(roi).clone();
  } else {
    square = paddedSquare(depth, size, crop, in.view);
  }
  // Unknown depth (NaN, infinite or 0) is filled from its neighbours.
  int known = 0;
  for (int r = 0; r < square.rows; ++r) {
    float* p = square.ptr<float>(r);
    for (int c = 0; c < square.cols; ++c) {
      if (!std::isfinite(p[c]) || p[c] <= 0) {
        p[c] = 0;
      } else {
        ++known;
      }
    }
  }
  if (known == 0) throw Error("depth image: no pixel in the crop has a depth");
  if (known < square.rows * square.cols) square = grasp::inpaintDepth(square);
  grasp::ImageView whole = grasp::ImageView::fit(square.size(), size);
  in.depth = whole.apply(square);
  in.depth -= cv::mean(in.depth)[0];
  cv::max(cv::min(in.depth, 1.0), -1.0, in.depth);
  return in;
}

}  // namespace orangesim::orange
