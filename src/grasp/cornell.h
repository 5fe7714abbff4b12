// grasp: the Cornell grasp dataset's files — `pcdXXXXcpos.txt` (four "x y" corner lines per
// rectangle) and `pcdXXXX.txt` point clouds turned into a 480 x 640 depth image (metres).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/rectangle.h"

namespace orangesim::grasp {

struct CornellGrasps {
  std::vector<GraspRect> rects;
  int skipped_nan = 0;  // rectangles with a NaN corner, skipped as the reference tools do
};

// Throws Error naming file and line for a non-numeric corner or a last rectangle with fewer
// than four lines; rectangles with NaN corners are skipped and counted.
CornellGrasps readCornellGrasps(const std::string& path);
void writeCornellGrasps(const std::string& path, const std::vector<GraspRect>& rects);

constexpr int kCornellRows = 480;
constexpr int kCornellCols = 640;

// Depth from a Cornell point cloud: each 5-field point line "x y z rgb index" puts
// sqrt(x^2 + y^2 + z^2) / 1000 at pixel (index / 640, index % 640); pixels without a point are 0.
// Header lines are skipped; a point line with a bad number or index is an Error naming the line.
cv::Mat readCornellPointCloudDepth(const std::string& path);

// Writes `depth` (metres, 480 x 640, 0 = no point) as an ASCII PCD point cloud in Cornell's
// layout, points placed along the rays of a pinhole camera of focal length `focal_px`.
void writeCornellPointCloud(const std::string& path, const cv::Mat& depth, double focal_px = 585.6);

// Fills the zero pixels of a depth image as the reference pipelines do: 1-pixel border,
// max-normalised, OpenCV Navier-Stokes inpainting with radius 1, scaled back.
cv::Mat inpaintDepth(const cv::Mat& depth);

}  // namespace orangesim::grasp
