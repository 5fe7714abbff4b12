// grasp: the mapping between a dataset image and the S x S grid the maps (and networks) use:
// a square crop, then a uniform scale. Conversions between the two happen only here.
#pragma once

#include <opencv2/core.hpp>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

// map = (image - (top, left)) * scale, for rows and columns alike.
struct ImageView {
  double top = 0.0;    // image pixels
  double left = 0.0;   // image pixels
  double scale = 1.0;  // map pixels per image pixel
  int size = 0;        // S: the map grid is size x size

  ImagePoint toMap(ImagePoint p) const;
  ImagePoint toImage(ImagePoint p) const;
  GraspRect toMap(const GraspRect& g) const;
  GraspRect toImage(const GraspRect& g) const;

  // Crops and resizes an image into the map grid (area interpolation when shrinking, linear when
  // growing); for depth pass cv::INTER_NEAREST to keep metric values unmixed at edges.
  cv::Mat apply(const cv::Mat& image, int interpolation = -1) const;

  // The view of an image of `image_size` into a size x size grid. crop = 0 takes the largest
  // centred square (the whole image when it is square, as for Jacquard); crop > 0 takes a
  // crop x crop square centred on `crop_center`, moved inside the image where it would stick out
  // (GG-CNN's Cornell protocol). Throws Error when the crop does not fit in the image.
  static ImageView fit(cv::Size image_size, int size, int crop = 0, ImagePoint crop_center = {});
};

}  // namespace orangesim::grasp
