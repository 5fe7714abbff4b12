#include "grasp/pictures.h"

#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace orangesim::grasp {
namespace {

const cv::Scalar kBinGrasp(255, 255, 0);  // cyan: the bin's best grasp
const cv::Scalar kBestGrasp(0, 0, 255);   // red: the overall best

cv::Point toCv(const ImagePoint& p) {
  return {static_cast<int>(std::lround(p.col)), static_cast<int>(std::lround(p.row))};
}

// Blends a [0, 1] map onto an image as a JET heat overlay where it is positive.
cv::Mat heatOverlay(const cv::Mat& bgr, const cv::Mat& value) {
  cv::Mat v8, heat, out = bgr.clone();
  value.convertTo(v8, CV_8U, 255.0);
  cv::applyColorMap(v8, heat, cv::COLORMAP_JET);
  for (int r = 0; r < out.rows; ++r) {
    for (int c = 0; c < out.cols; ++c) {
      const float a = std::min(1.0f, value.at<float>(r, c));
      if (a <= 0.02f) continue;  // a network's near-zero noise would tint everything
      const float alpha = 0.35f + 0.5f * a;
      auto& px = out.at<cv::Vec3b>(r, c);
      const auto& h = heat.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k)
        px[k] = cv::saturate_cast<uchar>((1 - alpha) * px[k] + alpha * h[k]);
    }
  }
  return out;
}

void label(cv::Mat& img, const std::string& text) {
  cv::putText(img, text, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat depthToBgr(const cv::Mat& depth) {
  cv::Mat valid = (depth > 0) & (depth == depth);
  double lo = 0, hi = 1;
  if (cv::countNonZero(valid) > 0) cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, valid);
  cv::Mat gray(depth.size(), CV_8U, cv::Scalar(0));
  const double span = hi > lo ? hi - lo : 1.0;
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      if (!valid.at<uchar>(r, c)) continue;
      gray.at<uchar>(r, c) =
          cv::saturate_cast<uchar>(60 + 180 * (hi - depth.at<float>(r, c)) / span);
    }
  }
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

void drawGrasp(cv::Mat& bgr, const GraspRect& g, const cv::Scalar& color) {
  const Corners p = g.corners();
  // p1-p2 and p3-p0 are the jaws (across the opening axis).
  cv::line(bgr, toCv(p[0]), toCv(p[1]), color, 1, cv::LINE_AA);
  cv::line(bgr, toCv(p[2]), toCv(p[3]), color, 1, cv::LINE_AA);
  cv::line(bgr, toCv(p[1]), toCv(p[2]), color, 2, cv::LINE_AA);
  cv::line(bgr, toCv(p[3]), toCv(p[0]), color, 2, cv::LINE_AA);
}

cv::Mat orangePanels(const cv::Mat& depth_bgr, const OrangeMaps& maps, const OrangeDecoding& d) {
  std::vector<cv::Mat> panels;
  const int n = maps.bins();
  for (int b = 0; b < n; ++b) {
    cv::Mat panel = heatOverlay(depth_bgr, finalQuality(maps, b));
    const DecodedGrasp& g = d.per_bin[static_cast<std::size_t>(b)];
    if (g.score > 0) drawGrasp(panel, g.rect, b == d.best.bin ? kBestGrasp : kBinGrasp);
    const int lo = -90 + 180 * b / n, hi = -90 + 180 * (b + 1) / n;
    label(panel, fmt::format("bin {} [{}, {}) deg  q={:.2f}", b, lo, hi, g.score));
    panels.push_back(panel);
  }
  cv::Mat out;
  cv::hconcat(panels, out);
  return out;
}

cv::Mat orangeStages(const cv::Mat& depth_bgr, const OrangeMaps& maps, const OrangeDecoding& d) {
  const int n = maps.bins();
  std::vector<cv::Mat> rows;
  for (int stage = 0; stage < 3; ++stage) {
    std::vector<cv::Mat> panels;
    for (int b = 0; b < n; ++b) {
      cv::Mat value = maps.quality[std::size_t(b)].clone();
      if (stage >= 1) cv::multiply(value, maps.graspability, value);
      if (stage >= 2) cv::multiply(value, maps.occupancy[std::size_t(b)], value);
      cv::Mat panel = heatOverlay(depth_bgr, value);
      const DecodedGrasp& g = d.per_bin[std::size_t(b)];
      if (stage == 2 && g.score > 0)
        drawGrasp(panel, g.rect, b == d.best.bin ? kBestGrasp : kBinGrasp);
      const char* name = stage == 0 ? "Q" : stage == 1 ? "Q*G" : "Q*G*O";
      const int lo = -90 + 180 * b / n, hi = -90 + 180 * (b + 1) / n;
      label(panel, fmt::format("{}  bin {} [{}, {}) deg", name, b, lo, hi));
      panels.push_back(panel);
    }
    cv::Mat row;
    cv::hconcat(panels, row);
    rows.push_back(row);
  }
  cv::Mat out;
  cv::vconcat(rows, out);
  return out;
}

cv::Mat ggcnnPanel(const cv::Mat& depth_bgr, const cv::Mat& filtered_quality,
                   const std::optional<DecodedGrasp>& d) {
  cv::Mat panel = heatOverlay(depth_bgr, filtered_quality);
  if (d) drawGrasp(panel, d->rect, kBestGrasp);
  label(panel, d ? fmt::format("GG-CNN  q={:.2f}", d->score) : std::string("GG-CNN  no peak"));
  return panel;
}

}  // namespace orangesim::grasp
