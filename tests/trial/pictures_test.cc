// A trial's pictures: the head depth's middle doubled with each bin's grasp in its colour and the
// executed one ringed, and the scene from the side.
#include "trial/pictures.h"

#include <gtest/gtest.h>

#include "sim/scene.h"

namespace orangesim::trial {
namespace {

TEST(Pictures, GraspsAreDrawnOverTheMiddleOfTheDepth) {
  const cv::Mat depth(480, 640, CV_32F, cv::Scalar(0.8f));
  DrawnGrasp g;
  g.rect.center = {240, 320};
  g.rect.angle = 0;
  g.rect.opening = 40;
  g.rect.jaw = 10;
  g.bin = 1;
  g.executed = true;
  const cv::Mat bare = drawGraspsOnDepth(depth, {});
  const cv::Mat drawn = drawGraspsOnDepth(depth, {g});
  ASSERT_EQ(drawn.type(), CV_8UC3);
  EXPECT_EQ(drawn.cols, 480);  // the middle 240 px, doubled
  EXPECT_EQ(drawn.rows, 480);
  EXPECT_GT(cv::norm(drawn, bare, cv::NORM_L1), 0);
  // Far from the grasp the picture is the depth alone.
  EXPECT_EQ(drawn.at<cv::Vec3b>(5, 5), bare.at<cv::Vec3b>(5, 5));
}

TEST(Pictures, TheSideViewShowsTheScene) {
  sim::SceneDescription d;
  d.boxes.push_back(sim::sceneBox("table", {1.2, 0.8, 0.04}, poseAt(0.8, 0, 0.7)));
  const auto world = sim::SceneModel(d).build();
  const auto camera = makeSideCamera();
  const cv::Mat view = sideView(*camera, *world);
  ASSERT_EQ(view.type(), CV_8UC3);
  EXPECT_EQ(view.cols, 480);
  EXPECT_EQ(view.rows, 360);
  EXPECT_GT(cv::norm(view, cv::NORM_L1), 0);  // the table is in it
}

}  // namespace
}  // namespace orangesim::trial
