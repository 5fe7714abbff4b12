#include "grasp/view.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace orangesim::grasp {

ImagePoint ImageView::toMap(ImagePoint p) const {
  return {(p.row - top) * scale, (p.col - left) * scale};
}

ImagePoint ImageView::toImage(ImagePoint p) const {
  return {p.row / scale + top, p.col / scale + left};
}

GraspRect ImageView::toMap(const GraspRect& g) const {
  return {toMap(g.center), g.angle, g.opening * scale, g.jaw * scale};
}

GraspRect ImageView::toImage(const GraspRect& g) const {
  return {toImage(g.center), g.angle, g.opening / scale, g.jaw / scale};
}

cv::Mat ImageView::apply(const cv::Mat& image, int interpolation) const {
  const int side = static_cast<int>(std::lround(size / scale));
  const cv::Rect roi(static_cast<int>(std::lround(left)), static_cast<int>(std::lround(top)), side,
                     side);
  if ((roi & cv::Rect(0, 0, image.cols, image.rows)) != roi) {
    throw Error("image of " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                " px is too small for a crop of " + std::to_string(side) + " px");
  }
  if (interpolation < 0) interpolation = side > size ? cv::INTER_AREA : cv::INTER_LINEAR;
  cv::Mat out;
  cv::resize(image(roi), out, cv::Size(size, size), 0, 0, interpolation);
  return out;
}

ImageView ImageView::fit(cv::Size image_size, int size, int crop, ImagePoint crop_center) {
  if (size <= 0) throw Error("map size must be positive, got " + std::to_string(size));
  const int rows = image_size.height, cols = image_size.width;
  const int shortest = std::min(rows, cols);
  if (crop > shortest) {
    throw Error("crop of " + std::to_string(crop) + " px does not fit an image of " +
                std::to_string(cols) + "x" + std::to_string(rows) + " px");
  }
  ImageView v;
  v.size = size;
  if (crop <= 0) {
    v.top = (rows - shortest) / 2;
    v.left = (cols - shortest) / 2;
    v.scale = static_cast<double>(size) / shortest;
    return v;
  }
  v.top = std::clamp(std::round(crop_center.row - crop / 2.0), 0.0, double(rows - crop));
  v.left = std::clamp(std::round(crop_center.col - crop / 2.0), 0.0, double(cols - crop));
  v.scale = static_cast<double>(size) / crop;
  return v;
}

}  // namespace orangesim::grasp
