// The ORANGE model behind the perception seam: a model with ORANGE heads proposes one grasp per
// orientation bin in the view's pixels, one with GG-CNN heads its best alone, and the proposer
// says which model it runs.
#include "proposers/orange_proposer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <torch/torch.h>

namespace orangesim::proposers {
namespace {

trial::DepthView tableView() {
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(300, 200, 60, 40)).setTo(0.9f);
  return {depth, render::Camera(render::astraIntrinsics(), Pose::Identity()), ""};
}

std::shared_ptr<const orange::Model> untrained(orange::Heads heads) {
  torch::manual_seed(5);
  orange::ModelCard card;
  card.network = {orange::Backbone::kGgCnn2, heads, 3, 16};
  card.input_size = 96;
  return std::make_shared<const orange::Model>(card);
}

TEST(OrangeProposer, OneGraspPerBinInTheViewsPixels) {
  const OrangeProposer p(untrained(orange::Heads::kOrange), "models/x", 1);
  const std::vector<grasp::DecodedGrasp> g = p.propose(tableView());
  ASSERT_EQ(g.size(), 3u);
  for (int b = 0; b < 3; ++b) {
    EXPECT_EQ(g[std::size_t(b)].bin, b);
    EXPECT_GE(g[std::size_t(b)].rect.center.col, 0);
    EXPECT_LT(g[std::size_t(b)].rect.center.col, 640);
  }
  EXPECT_EQ(p.describe(), "model models/x");
}

TEST(OrangeProposer, GgcnnHeadsProposeTheirBestAlone) {
  const OrangeProposer p(untrained(orange::Heads::kGgCnn), "models/g", 1);
  EXPECT_LE(p.propose(tableView()).size(), 1u);
}

}  // namespace
}  // namespace orangesim::proposers
