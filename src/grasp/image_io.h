// grasp: reading and writing the images of grasp datasets — float depth in metres (TIFF, PNG in
// millimetres, EXR) and the size of an image from its header without decoding it.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace orangesim::grasp {

// A single-channel CV_32F depth image in metres. Float TIFF/EXR are taken as metres; 16-bit PNG
// or TIFF as millimetres (the usual sensor convention). Throws Error naming the file when it
// cannot be read, has several channels, or holds an unsupported type.
cv::Mat readDepth(const std::string& path);

// Writes float metres as a 32-bit float TIFF (deflate with the floating-point predictor);
// throws Error naming the file.
void writeDepthTiff(const std::string& path, const cv::Mat& depth);

// Width and height from a PNG or TIFF header (falls back to decoding other formats). Throws
// Error naming the file when it is missing or not an image.
cv::Size readImageSize(const std::string& path);

// cv::imwrite that throws Error naming the file on failure.
void writeImage(const std::string& path, const cv::Mat& image);

}  // namespace orangesim::grasp
