#include "grasp/cornell.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "core/error.h"
#include "grasp/parse_number.h"

namespace orangesim::grasp {
namespace {

std::vector<std::string> splitWhitespace(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

}  // namespace

CornellGrasps readCornellGrasps(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open grasp file");
  CornellGrasps out;
  Corners corners;
  int filled = 0, first_line = 0;
  bool has_nan = false;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (internal::trimmed(line).empty()) continue;
    const auto fields = splitWhitespace(line);
    double x, y;
    if (fields.size() != 2 || !internal::parseDouble(fields[0], x) ||
        !internal::parseDouble(fields[1], y)) {
      throw fileError(path, n, "expected a corner 'x y', got '" + internal::trimmed(line) + "'");
    }
    if (filled == 0) first_line = n;
    if (std::isnan(x) || std::isnan(y)) has_nan = true;
    corners[filled++] = {y, x};
    if (filled == 4) {
      if (has_nan) {
        ++out.skipped_nan;  // Cornell's convention for a rectangle left out: NaN corners
      } else {
        const GraspRect g = GraspRect::fromCorners(corners);
        const std::string problem = graspRectProblem(g);
        if (!problem.empty()) throw fileError(path, first_line, problem);
        out.rects.push_back(g);
      }
      filled = 0;
      has_nan = false;
    }
  }
  if (filled != 0) {
    throw fileError(path, first_line,
                    "rectangle has only " + std::to_string(filled) + " of 4 corners");
  }
  return out;
}

void writeCornellGrasps(const std::string& path, const std::vector<GraspRect>& rects) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw fileError(path, 0, "cannot write grasp file");
  for (const auto& g : rects) {
    for (const auto& p : g.corners()) out << fmt::format("{} {}\n", p.col, p.row);
  }
  if (!out.flush()) throw fileError(path, 0, "failed writing grasp file");
}

cv::Mat readCornellPointCloudDepth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open point cloud");
  cv::Mat depth = cv::Mat::zeros(kCornellRows, kCornellCols, CV_32F);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto f = splitWhitespace(line);
    double first;
    // Header lines (FIELDS, SIZE, ...) do not start with a number; a point line has 5 fields.
    if (f.size() != 5 || !internal::parseDouble(f[0], first)) continue;
    double xyz[3], index;
    for (int i = 0; i < 3; ++i) {
      if (!internal::parseDouble(f[static_cast<std::size_t>(i)], xyz[i]) ||
          !std::isfinite(xyz[i])) {
        throw fileError(
            path, n, "point coordinate '" + f[static_cast<std::size_t>(i)] + "' is not a number");
      }
    }
    if (!internal::parseDouble(f[4], index) || index < 0 || index != std::floor(index) ||
        index >= double(kCornellRows) * kCornellCols) {
      throw fileError(path, n, "point index '" + f[4] + "' is not a pixel of a 640x480 image");
    }
    const long i = static_cast<long>(index);
    depth.at<float>(static_cast<int>(i / kCornellCols), static_cast<int>(i % kCornellCols)) =
        static_cast<float>(std::sqrt(xyz[0] * xyz[0] + xyz[1] * xyz[1] + xyz[2] * xyz[2]) / 1000.0);
  }
  return depth;
}

void writeCornellPointCloud(const std::string& path, const cv::Mat& depth, double focal_px) {
  if (depth.rows != kCornellRows || depth.cols != kCornellCols || depth.type() != CV_32F) {
    throw Error("a Cornell point cloud needs a 640x480 float depth image");
  }
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw fileError(path, 0, "cannot write point cloud");
  long points = cv::countNonZero(depth);
  out << "# .PCD v.7 - Point Cloud Data file format\nFIELDS x y z rgb index\nSIZE 4 4 4 4 4\n"
      << "TYPE F F F F U\nCOUNT 1 1 1 1 1\nPOINTS " << points << "\nDATA ascii\n";
  const double cr = (kCornellRows - 1) / 2.0, cc = (kCornellCols - 1) / 2.0;
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      const double range_mm = depth.at<float>(r, c) * 1000.0;
      if (range_mm <= 0) continue;
      const double dx = (c - cc) / focal_px, dy = (r - cr) / focal_px;
      const double k = range_mm / std::sqrt(dx * dx + dy * dy + 1.0);
      out << fmt::format("{} {} {} 0 {}\n", dx * k, dy * k, k, r * kCornellCols + c);
    }
  }
  if (!out.flush()) throw fileError(path, 0, "failed writing point cloud");
}

cv::Mat inpaintDepth(const cv::Mat& depth) {
  cv::Mat bordered;
  cv::copyMakeBorder(depth, bordered, 1, 1, 1, 1, cv::BORDER_DEFAULT);
  cv::Mat mask = (bordered == 0);
  double scale;
  cv::minMaxLoc(cv::abs(bordered), nullptr, &scale);
  if (scale == 0) return depth.clone();  // nothing to inpaint from
  bordered.convertTo(bordered, CV_32F, 1.0 / scale);
  cv::Mat filled;
  cv::inpaint(bordered, mask, filled, 1, cv::INPAINT_NS);
  return filled(cv::Rect(1, 1, depth.cols, depth.rows)) * scale;
}

}  // namespace orangesim::grasp
