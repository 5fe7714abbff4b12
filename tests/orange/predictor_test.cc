// The predictor's plumbing: a camera-sized depth image in, per-bin maps and grasps in camera
// pixels out, for ORANGE and GG-CNN heads.
#include "orange/predictor.h"

#include <gtest/gtest.h>

#include "orange/detail_decode.h"
#include "orange/detail_model.h"

namespace orangesim::orange {
namespace {

cv::Mat cameraDepth() {
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(300, 200, 60, 40)).setTo(0.9f);
  depth(cv::Rect(10, 10, 4, 4)).setTo(0.0f);  // a hole, inpainted
  return depth;
}

TEST(Predictor, OrangeGivesPerBinMapsAndGraspsInCameraPixels) {
  torch::manual_seed(2);
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
  card.input_size = 96;
  const Model model(card);
  const Predictor predictor(model, 1);
  const Prediction p = predictor.predict(cameraDepth(), 400);
  ASSERT_EQ(p.maps.bins(), 3);
  ASSERT_EQ(p.final_quality.size(), 3u);
  EXPECT_EQ(p.final_quality[0].rows, 96);
  ASSERT_TRUE(p.best.has_value());
  ASSERT_EQ(p.per_bin.size(), 3u);
  // The best grasp is the best of its bin; all lie in the 400 px crop of the camera image.
  EXPECT_DOUBLE_EQ(p.best->score, p.per_bin[std::size_t(p.best->bin)].score);
  for (const grasp::DecodedGrasp& g : p.per_bin) {
    EXPECT_GE(g.rect.center.col, 120 - 1e-9);
    EXPECT_LE(g.rect.center.col, 520);
    EXPECT_GE(g.rect.center.row, 40 - 1e-9);
    EXPECT_LE(g.rect.center.row, 440);
  }
  // Camera pixels: the network's pixel maps back through the crop's view.
  const grasp::DecodedGrasp in_map = grasp::decodeOrange(p.maps, card.width_scale).best;
  EXPECT_NEAR(p.best->rect.center.col, p.view.toImage(in_map.rect).center.col, 1e-9);
  EXPECT_NEAR(p.best->rect.opening, in_map.rect.opening / p.view.scale, 1e-9);
}

TEST(Predictor, GgcnnHeadsUseTheBaselinesDecoding) {
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kGgCnn, 1, 16};
  card.input_size = 64;
  const Model model(card);
  const Prediction p = Predictor(model).predict(cameraDepth());
  EXPECT_TRUE(p.per_bin.empty());
  EXPECT_TRUE(p.final_quality.empty());
  EXPECT_DOUBLE_EQ(p.view.scale, 64.0 / 480);
}

// A model trained on a crop (card.input_crop) sees that crop by default; a caller may ask for
// another.
TEST(Predictor, UsesTheCropTheModelTrainedOn) {
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kGgCnn, 1, 16};
  card.input_size = 64;
  card.input_crop = 160;
  const Model model(card);
  const Predictor predictor(model);
  const Prediction own = predictor.predict(cameraDepth());
  EXPECT_DOUBLE_EQ(own.view.scale, 64.0 / 160);
  EXPECT_DOUBLE_EQ(own.view.left, (640 - 160) / 2);
  EXPECT_DOUBLE_EQ(own.view.top, (480 - 160) / 2);
  EXPECT_DOUBLE_EQ(predictor.predict(cameraDepth(), 0).view.scale, 64.0 / 480);
}

// A head that no loss term trained is left out of the final quality: with Gamma's logits at -20
// (sigma ~ 2e-9) the trained model's quality is ~0, the one trained without the Gamma term
// ignores it.
TEST(Predictor, UntrainedHeadsAreLeftOutOfTheFinalQuality) {
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 2, 16};
  internal::HeadOutputs out;
  for (torch::Tensor* t : {&out.quality, &out.cos, &out.sin, &out.width, &out.orientation})
    *t = torch::full({1, 2, 8, 8}, 0.5);
  out.graspability = torch::full({1, 1, 8, 8}, -20.0);
  EXPECT_LT(internal::decodeOutputs(card, out, 0).best->score, 1e-6);
  card.loss.graspability = false;
  EXPECT_NEAR(internal::decodeOutputs(card, out, 0).best->score, 0.5 / (1 + std::exp(-0.5)), 1e-6);
  // O is trained by the bin classification or by the attention term; without both it is out.
  card.loss.orientation = false;
  EXPECT_NEAR(internal::decodeOutputs(card, out, 0).best->score, 0.5 / (1 + std::exp(-0.5)), 1e-6);
  card.loss.attention = false;
  EXPECT_NEAR(internal::decodeOutputs(card, out, 0).best->score, 0.5, 1e-6);
}

}  // namespace
}  // namespace orangesim::orange
