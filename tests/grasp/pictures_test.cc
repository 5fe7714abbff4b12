// Pictures of maps for people: depth as grey (near bright, nothing black), a grasp drawn where
// it is, and one panel per bin side by side.
#include "grasp/pictures.h"

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

TEST(Pictures, DepthAsGreyAndGraspsDrawnOnIt) {
  cv::Mat depth(40, 60, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(20, 10, 10, 10)).setTo(0.5f);
  depth.at<float>(0, 0) = 0.0f;
  cv::Mat bgr = depthToBgr(depth);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.size(), depth.size());
  EXPECT_GT(bgr.at<cv::Vec3b>(15, 25)[0], bgr.at<cv::Vec3b>(30, 50)[0]);  // nearer is brighter
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  const cv::Mat before = bgr.clone();
  GraspRect g;
  g.center = {20, 30};
  g.opening = 20;
  g.jaw = 6;
  drawGrasp(bgr, g, {0, 0, 255});
  EXPECT_GT(cv::norm(bgr, before, cv::NORM_L1), 0);
  EXPECT_EQ(bgr.at<cv::Vec3b>(39, 0), before.at<cv::Vec3b>(39, 0));  // far from it, untouched
}

TEST(Pictures, OnePanelPerBin) {
  const int size = 32, bins = 3;
  OrangeMaps maps;
  auto zeros = [&] { return cv::Mat(size, size, CV_32F, cv::Scalar(0.0f)); };
  for (int b = 0; b < bins; ++b) {
    for (auto* m : {&maps.quality, &maps.cos2, &maps.sin2, &maps.width}) m->push_back(zeros());
    maps.occupancy.push_back(cv::Mat(size, size, CV_32F, cv::Scalar(1.0f)));
    maps.quality.back().at<float>(16, 8 + 4 * b) = 1.0f;
  }
  maps.graspability = cv::Mat(size, size, CV_32F, cv::Scalar(1.0f));
  const OrangeDecoding d = decodeOrange(maps, 150);
  const cv::Mat depth = depthToBgr(cv::Mat(size, size, CV_32F, cv::Scalar(0.8f)));
  const cv::Mat panels = orangePanels(depth, maps, d);
  EXPECT_GE(panels.cols, bins * size);
  EXPECT_GE(panels.rows, size);
  const cv::Mat stages = orangeStages(depth, maps, d);
  EXPECT_GE(stages.rows, 3 * size);  // a row per stage
}

}  // namespace
}  // namespace orangesim::grasp
