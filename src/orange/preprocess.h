// orange: a camera's depth image as the network takes it (ORANGE.md "Training", "Inference"):
// the centred square crop, holes (NaN, 0) filled by inpainting as the reference pipelines do,
// resized to S x S, then d - mean(d) clipped to [-1, 1]. The crop's mapping back to the camera
// image is kept, so a grasp found in the network's image lands on the right camera pixel.
#pragma once

#include <opencv2/core.hpp>

#include "grasp/view.h"

namespace orangesim::orange {

struct NetworkInput {
  cv::Mat depth;          // size x size, CV_32F, in [-1, 1]
  grasp::ImageView view;  // network pixels <-> camera pixels, as ground-truth maps use it
};

// `depth` in metres (CV_32F, NaN or 0 where unknown); `crop` pixels square from the image centre,
// 0 for the whole shorter side. A crop larger than the image (up to 4 times its shorter side: a
// metric crop of a far or wide camera) reaches past its edges, which are repeated outwards.
// Throws orangesim::Error for an empty or non-float image, a crop beyond that or a size below
// 8, and when no pixel has a depth.
NetworkInput prepareDepth(const cv::Mat& depth, int size = 320, int crop = 0);

// The pixels of a metric crop (ModelCard::input_extent): `extent` m at the median depth of the
// image's middle (a square of an eighth of its shorter side, at least 5 pixels; the whole image
// when that holds no depth), through a camera of focal length `fx` pixels; even, at least 8.
// Throws orangesim::Error when fx is not positive or no pixel has a depth.
int metricCrop(const cv::Mat& depth, double extent, double fx);

// Whether the square prepareDepth would crop (`crop` as there) holds any pixel with a depth:
// false for a view of nothing, which has no grasp to find. True for an image prepareDepth would
// refuse for another reason (its error says which).
bool cropSeesDepth(const cv::Mat& depth, int crop = 0);

}  // namespace orangesim::orange
