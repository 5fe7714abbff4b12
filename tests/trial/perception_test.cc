// The perception seam: proposals ranked by score (equal scores keep their order), the best of
// none is none, and a captured view is the camera's depth with its camera.
#include "trial/perception.h"

#include <gtest/gtest.h>

#include "sim/scene.h"

namespace orangesim::trial {
namespace {

// Gives fixed grasps whatever it sees.
class Fixed : public GraspProposer {
 public:
  explicit Fixed(std::vector<grasp::DecodedGrasp> grasps) : grasps_(std::move(grasps)) {}
  std::vector<grasp::DecodedGrasp> propose(const DepthView&) const override { return grasps_; }
  std::string describe() const override { return "fixed"; }

 private:
  std::vector<grasp::DecodedGrasp> grasps_;
};

grasp::DecodedGrasp scored(double score, int bin) {
  grasp::DecodedGrasp g;
  g.score = score;
  g.bin = bin;
  return g;
}

DepthView blank() {
  return {cv::Mat(48, 64, CV_32F, cv::Scalar(0.0f)),
          render::Camera(render::astraIntrinsics(), Pose::Identity()), ""};
}

TEST(Perception, ProposalsAreRankedByScoreStably) {
  const Fixed p({scored(0.2, 0), scored(0.9, 1), scored(0.2, 2), scored(0.5, 3)});
  const auto ranked = rankedProposals(p, blank());
  ASSERT_EQ(ranked.size(), 4u);
  EXPECT_EQ(ranked[0].bin, 1);
  EXPECT_EQ(ranked[1].bin, 3);
  EXPECT_EQ(ranked[2].bin, 0);  // equal scores keep their order
  EXPECT_EQ(ranked[3].bin, 2);
  EXPECT_EQ(bestProposal(p, blank())->bin, 1);
  EXPECT_FALSE(bestProposal(Fixed({}), blank()).has_value());
}

TEST(Perception, ACapturedViewIsTheCamerasDepthAndItsCamera) {
  sim::SceneDescription d;
  d.boxes.push_back(sim::sceneBox("floor", {4, 4, 0.1}, poseAt(0, 0, -0.05)));
  const auto world = sim::SceneModel(d).build();
  render::DepthCamera camera(render::CameraIntrinsics::fromFieldOfView(64, 48, 1.0, 0.1, 5.0));
  const Pose optical = render::lookAt({0, 0, 1}, {0, 0, 0});
  const DepthView v = captureView(camera, *world, optical);
  ASSERT_EQ(v.depth.type(), CV_32F);
  EXPECT_EQ(v.depth.cols, 64);
  EXPECT_EQ(v.depth.rows, 48);
  EXPECT_NEAR(v.depth.at<float>(24, 32), 1.0f, 1e-3);
  EXPECT_TRUE(v.camera.worldFromOptical().isApprox(optical));
  EXPECT_EQ(v.camera.intrinsics().width, 64);
  // Through the sensor model: other depths, about the same on average, the same for one seed.
  const DepthView a = captureView(camera, *world, optical, render::DepthNoise{}, 7);
  const DepthView b = captureView(camera, *world, optical, render::DepthNoise{}, 7);
  const DepthView c = captureView(camera, *world, optical, render::DepthNoise{}, 8);
  EXPECT_EQ(cv::countNonZero(a.depth != b.depth), 0);
  EXPECT_GT(cv::countNonZero(a.depth != v.depth), 64 * 48 / 4);
  EXPECT_GT(cv::countNonZero(a.depth != c.depth), 0);
  EXPECT_NEAR(cv::mean(a.depth)[0], cv::mean(v.depth)[0], 0.01);
}

}  // namespace
}  // namespace orangesim::trial
