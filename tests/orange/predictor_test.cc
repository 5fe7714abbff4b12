// The predictor's plumbing: a camera-sized depth image in, per-bin maps and grasps in camera
// pixels out, for ORANGE and GG-CNN heads.
#include "orange/predictor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/units.h"
#include "orange/detail_decode.h"
#include "orange/detail_model.h"
#include "orange/preprocess.h"
#include "render/camera.h"

namespace orangesim::orange {
namespace {

cv::Mat cameraDepth() {
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(300, 200, 60, 40)).setTo(0.9f);
  depth(cv::Rect(10, 10, 4, 4)).setTo(0.0f);  // a hole, inpainted
  return depth;
}

// An untrained GG-CNN2 with three ORANGE bins and a 96-pixel input, the same weights each time.
ModelCard untrainedOrangeCard() {
  torch::manual_seed(2);
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
  card.input_size = 96;
  return card;
}

TEST(Predictor, OrangeGivesPerBinMapsAndGraspsInCameraPixels) {
  const ModelCard card = untrainedOrangeCard();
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

// More grasps a bin: the per-bin best stay the paper's, the next peaks come in camera pixels as
// the decoding of the same maps gives them, and a request for none is an error.
TEST(Predictor, KeepsEachBinsNextPeaksInCameraPixels) {
  const ModelCard card = untrainedOrangeCard();
  const Model model(card);
  Predictor predictor(model, 1);
  const Prediction one = predictor.predict(cameraDepth(), 400);
  EXPECT_TRUE(one.runners_up.empty());
  const grasp::PeakOptions peaks{3, 8, 4};
  predictor.keepPeaks(peaks);
  const Prediction more = predictor.predict(cameraDepth(), 400);
  ASSERT_EQ(more.per_bin.size(), 3u);
  EXPECT_LE(more.runners_up.size(), 6u);
  EXPECT_FALSE(more.runners_up.empty());
  grasp::OrangeDecodeOptions o;
  o.width_scale = card.width_scale;
  o.peaks = peaks;
  const grasp::OrangeDecoding in_map = grasp::decodeOrange(more.maps, o);
  ASSERT_EQ(in_map.runners_up.size(), more.runners_up.size());
  for (std::size_t i = 0; i < in_map.runners_up.size(); ++i) {
    const grasp::GraspRect r = more.view.toImage(in_map.runners_up[i].rect);
    EXPECT_NEAR(more.runners_up[i].rect.center.row, r.center.row, 1e-9);
    EXPECT_NEAR(more.runners_up[i].rect.center.col, r.center.col, 1e-9);
    EXPECT_EQ(more.runners_up[i].bin, in_map.runners_up[i].bin);
  }
  EXPECT_THROW(predictor.keepPeaks({0, 8, 0}), Error);
  EXPECT_THROW(predictor.keepPeaks({2, -1, 0}), Error);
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

// Straight down from 0.7 m onto a 3 x 6 cm block, 4 cm tall, on a floor (z = 0): the depth a
// square camera of `pixels` and a 35 degree field of view sees.
struct BlockView {
  render::Camera camera;
  cv::Mat depth;
};
BlockView blockView(int pixels) {
  const auto k =
      render::CameraIntrinsics::fromFieldOfView(pixels, pixels, degreesToRadians(35), 0.1, 4.0);
  BlockView v{render::Camera(k, render::lookAt({0.01, 0.02, 0.7}, {0.01, 0.02, 0.0})), {}};
  v.depth = cv::Mat(pixels, pixels, CV_32F);
  const Eigen::Vector3d eye = v.camera.worldFromOptical().translation();
  const Eigen::AlignedBox3d block(Eigen::Vector3d(-0.025, -0.05, 0),
                                  Eigen::Vector3d(0.025, 0.05, 0.05));
  for (int r = 0; r < pixels; ++r)
    for (int c = 0; c < pixels; ++c) {
      const Eigen::Vector3d dir = (v.camera.deproject(c + 0.5, r + 0.5, 1.0) - eye).normalized();
      double t = -eye.z() / dir.z();  // the floor
      double lo = 0, hi = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        const double p = (block.min()[a] - eye[a]) / dir[a], q = (block.max()[a] - eye[a]) / dir[a];
        lo = std::max(lo, std::min(p, q));
        hi = std::min(hi, std::max(p, q));
      }
      if (lo <= hi) t = std::min(t, lo);
      v.depth.at<float>(r, c) =
          float((v.camera.worldFromOptical().inverse() * (eye + t * dir)).z());
    }
  return v;
}

// A model that crops by metres (card.input_extent) sees the same scene through a camera of twice
// the resolution as the same network image, so its grasp is the same in metres: its centre on
// the floor plane's scale, its opening and its angle.
// The best grasp through a camera of `pixels`, in metres: its centre's surface point, its
// opening there and its angle.
struct MetricGrasp {
  Eigen::Vector3d centre;
  double opening = 0, angle = 0;
};
MetricGrasp metricGrasp(const Predictor& predictor, int pixels) {
  const BlockView v = blockView(pixels);
  const double fx = v.camera.intrinsics().fx;
  const Prediction p = predictor.predict(v.depth, -1, fx);
  if (!p.best) throw Error("no grasp");
  const grasp::GraspRect& g = p.best->rect;
  const double d = v.depth.at<float>(int(g.center.row), int(g.center.col));
  return {v.camera.deproject(g.center.col + 0.5, g.center.row + 0.5, d), g.opening * d / fx,
          g.angle};
}

// A model that crops by metres (card.input_extent) sees the same scene through a camera of twice
// the resolution as the same network image, so its grasp is the same in metres: its centre, its
// opening and its angle. A pixel crop sees another part of the scene at another scale.
TEST(Predictor, AMetricCropGivesTheSameGraspInMetresAtTwoResolutions) {
  Model model = Model::load(std::string(ORANGESIM_SOURCE_DIR) + "/models/default");
  model.card().input_extent = 0.24;
  const Predictor predictor(model, 1);
  const BlockView v = blockView(640);
  EXPECT_EQ(modelCrop(model.card(), v.depth, v.camera.intrinsics().fx),
            metricCrop(v.depth, 0.24, v.camera.intrinsics().fx));
  const MetricGrasp a = metricGrasp(predictor, 320), b = metricGrasp(predictor, 640);
  EXPECT_LT((a.centre - b.centre).norm(), 0.005);
  EXPECT_NEAR(a.opening, b.opening, 0.005);
  EXPECT_LT(grasp::angleDifference(a.angle, b.angle), degreesToRadians(10));
  // Without the focal length it cannot know its scale, and says so.
  EXPECT_THROW(predictor.predict(v.depth), Error);

  model.card().input_extent = 0;
  model.card().input_crop =
      metricCrop(blockView(320).depth, 0.24, blockView(320).camera.intrinsics().fx);
  const Predictor pixels(model, 1);
  const MetricGrasp c = metricGrasp(pixels, 320), d = metricGrasp(pixels, 640);
  EXPECT_LT((a.centre - c.centre).norm(), 1e-3);  // at 320 px the two crops are one
  EXPECT_GT((c.centre - d.centre).norm() + std::abs(c.opening - d.opening), 0.01);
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
