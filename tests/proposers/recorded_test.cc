// Proposals decided before the view: a dataset's first annotation for the view of its name, a
// prediction file's first grasp, a scripted function's; nothing for a view they hold nothing
// for, and an error for a depth image of the wrong type.
#include "proposers/recorded.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "grasp/jacquard.h"
#include "grasp/synthetic_dataset.h"
#include "testutil/temp_dir.h"

namespace orangesim::proposers {
namespace {

trial::DepthView viewNamed(const std::string& name) {
  return {cv::Mat(64, 64, CV_32F, cv::Scalar(0.8f)),
          render::Camera(render::astraIntrinsics(), Pose::Identity()), name};
}

TEST(Recorded, TheOracleGivesTheFirstAnnotationOfTheViewsImage) {
  testing::TempDir dir;
  grasp::SynthOptions o;
  o.images = 2;
  o.image_size = 64;
  grasp::writeSyntheticDataset(dir / "s", o, false);
  const grasp::Dataset d = grasp::Dataset::open(dir / "s");
  const AnnotationProposer oracle(d);
  const std::string name = d.samples()[1].name;
  const std::vector<grasp::DecodedGrasp> g = oracle.propose(viewNamed(name));
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].rect.center.col, d.grasps(1).front().center.col);
  EXPECT_EQ(g[0].bin, -1);
  EXPECT_TRUE(oracle.propose(viewNamed("not_in_the_dataset")).empty());
}

TEST(Recorded, PredictionsAndScriptsByName) {
  grasp::Predictions p;
  grasp::GraspRect r;
  r.center = {10, 20};
  r.opening = 15;
  p.by_image["a"] = {r, r};
  const PredictionProposer predictions(p, "preds.txt");
  ASSERT_EQ(predictions.propose(viewNamed("a")).size(), 1u);
  EXPECT_EQ(predictions.propose(viewNamed("a"))[0].rect.center.col, 20);
  EXPECT_TRUE(predictions.propose(viewNamed("b")).empty());
  EXPECT_EQ(predictions.describe(), "predictions preds.txt");
  const ScriptedProposer script(
      [](const trial::DepthView& v) {
        grasp::DecodedGrasp g;
        g.rect.center = {double(v.depth.rows) / 2, double(v.depth.cols) / 2};
        return std::vector<grasp::DecodedGrasp>{g};
      },
      "the middle");
  EXPECT_EQ(script.propose(viewNamed(""))[0].rect.center.row, 32);
  trial::DepthView wrong = viewNamed("a");
  wrong.depth = cv::Mat(8, 8, CV_8U, cv::Scalar(1));
  EXPECT_THROW(predictions.propose(wrong), Error);
  EXPECT_THROW(script.propose(wrong), Error);
}

}  // namespace
}  // namespace orangesim::proposers
