#include "orange/preprocess.h"

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "grasp/cornell.h"

namespace orangesim::orange {

bool cropSeesDepth(const cv::Mat& depth, int crop) {
  if (depth.empty() || depth.type() != CV_32F) return true;
  const int side = std::min(depth.rows, depth.cols);
  if (crop == 0) crop = side;
  if (crop < 1 || crop > side) return true;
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

NetworkInput prepareDepth(const cv::Mat& depth, int size, int crop) {
  if (depth.empty() || depth.type() != CV_32F || depth.channels() != 1)
    throw Error(
        "depth image: need one float channel in metres, got " +
        (depth.empty() ? std::string("an empty image") : "type " + std::to_string(depth.type())));
  if (size < 8) throw Error("network input size must be at least 8, not " + std::to_string(size));
  const int side = std::min(depth.rows, depth.cols);
  if (crop == 0) crop = side;
  if (crop < 1 || crop > side)
    throw Error("crop of " + std::to_string(crop) + " px does not fit the " +
                std::to_string(depth.cols) + "x" + std::to_string(depth.rows) + " depth image");
  NetworkInput in;
  in.view = grasp::ImageView::fit(depth.size(), size, crop,
                                  grasp::ImagePoint{depth.rows / 2.0, depth.cols / 2.0});
  const cv::Rect roi(int(in.view.left), int(in.view.top), crop, crop);
  cv::Mat square = depth(roi).clone();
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
