#include "trial/pictures.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "core/units.h"
#include "grasp/pictures.h"

namespace orangesim::trial {

cv::Mat drawGraspsOnDepth(const cv::Mat& head_depth, const std::vector<DrawnGrasp>& grasps) {
  cv::Mat bgr = grasp::depthToBgr(head_depth);
  const cv::Scalar colours[] = {{60, 60, 255}, {60, 220, 60}, {255, 140, 40}, {0, 200, 255}};
  for (const DrawnGrasp& g : grasps) {
    const cv::Scalar colour = colours[std::max(0, g.bin) % 4];
    grasp::drawGrasp(bgr, g.rect, colour);
    if (g.executed) cv::circle(bgr, {int(g.rect.center.col), int(g.rect.center.row)}, 6, colour, 2);
  }
  const int side = std::min({240, bgr.cols, bgr.rows});
  const cv::Rect middle((bgr.cols - side) / 2, (bgr.rows - side) / 2, side, side);
  cv::Mat out;
  cv::resize(bgr(middle), out, {2 * side, 2 * side}, 0, 0, cv::INTER_NEAREST);
  return out;
}

std::unique_ptr<render::DepthCamera> makeSideCamera() {
  return std::make_unique<render::DepthCamera>(
      render::CameraIntrinsics::fromFieldOfView(480, 360, degreesToRadians(50), 0.1, 6.0));
}

namespace {

cv::Mat colourFrom(render::DepthCamera& camera, const sim::World& world, const Eigen::Vector3d& eye,
                   const Eigen::Vector3d& target) {
  const render::Frame f = camera.capture(world, render::lookAt(eye, target));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

cv::Mat sideView(render::DepthCamera& camera, const sim::World& world) {
  const Eigen::Vector3d target(0.45, 0.0, 0.9);
  return colourFrom(camera, world, target + Eigen::Vector3d(1.1, 0.9, 0.5), target);
}

cv::Mat closeUp(render::DepthCamera& camera, const sim::World& world, const Eigen::Vector3d& target,
                double side) {
  const Eigen::Vector3d from = Eigen::Vector3d(0.3, side, 0.35).normalized();
  return colourFrom(camera, world, target + 0.45 * from, target);
}

}  // namespace orangesim::trial
