// Learning works end to end: GG-CNN2 with ORANGE heads overfits a handful of synthetic images
// (the loss falls tenfold) and the best grasp decoded from its own outputs matches an annotation
// of each image at IoU 0.25. Adam at the paper's 0.002, 800 steps of the 4 images at S = 64; at
// 450 steps one image still missed, at 600 and 800 all four hit with IoU 0.55-0.72.
#include <gtest/gtest.h>

#include "grasp/decode.h"
#include "grasp/maps.h"
#include "grasp/metric.h"
#include "grasp/synthetic_dataset.h"
#include "orange/detail_loss.h"
#include "orange/detail_networks.h"
#include "orange/detail_tensors.h"
#include "orange/preprocess.h"

namespace orangesim::orange::internal {
namespace {

TEST(Training, GgCnn2OrangeOverfitsAFewImages) {
  torch::manual_seed(1);
  torch::set_num_threads(2);
  constexpr int kImages = 4, kSize = 64;
  grasp::SynthOptions synth;
  synth.image_size = 256;
  synth.max_objects = 1;
  synth.scene_width = 0.30;  // objects of 12-25 map pixels
  grasp::MapOptions map_options;
  map_options.size = kSize;
  map_options.width_scale = 150.0 * kSize / 320;  // ORANGE.md's 150 px at S = 320, scaled to S
  grasp::MapBuilder builder(map_options);
  std::vector<cv::Mat> depths;
  std::vector<grasp::OrangeMaps> maps(kImages);
  std::vector<std::vector<grasp::GraspRect>> truths;
  std::vector<grasp::ImageView> views;
  for (int i = 0; i < kImages; ++i) {
    const grasp::SynthScene scene = grasp::synthesizeScene(synth, i);
    const NetworkInput in = prepareDepth(scene.depth, kSize);
    depths.push_back(in.depth);
    views.push_back(in.view);
    std::vector<grasp::GraspRect> rects;
    for (const auto& g : scene.grasps) rects.push_back(in.view.toMap(g));
    builder.buildOrange(rects, maps[std::size_t(i)]);
    truths.push_back(scene.grasps);
  }
  const torch::Tensor x = depthBatch(depths);
  const Targets t = orangeTargets(maps);

  auto net = makeNetwork({Backbone::kGgCnn2, Heads::kOrange, 3, 16});
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(0.002));
  double first = 0, last = 0;
  for (int step = 0; step < 800; ++step) {
    adam.zero_grad();
    const LossTerms loss = orangeLoss(net->forward(x), t, {});
    loss.total.backward();
    adam.step();
    (step == 0 ? first : last) = loss.total.item<double>();
  }
  EXPECT_LT(last, first / 10) << "loss " << first << " -> " << last;

  torch::NoGradGuard no_grad;
  const HeadOutputs out = net->forward(x);
  for (int i = 0; i < kImages; ++i) {
    const grasp::DecodedGrasp best =
        grasp::decodeOrange(orangeMaps(out, i), map_options.width_scale).best;
    const grasp::GraspRect in_image = views[std::size_t(i)].toImage(best.rect);
    const grasp::Match m = grasp::bestMatch(in_image, truths[std::size_t(i)]);
    EXPECT_TRUE(grasp::isHit(m.best_iou, 0.25)) << "image " << i << ": IoU " << m.best_iou;
  }
}

}  // namespace
}  // namespace orangesim::orange::internal
