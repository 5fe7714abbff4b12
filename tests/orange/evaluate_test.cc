// A model scored on a dataset: one result per asked image in the asked order, each its best grasp
// matched against that image's annotations, and the accuracy counted over annotated images only.
#include "orange/evaluate.h"

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "grasp/dataset.h"
#include "grasp/jacquard.h"
#include "grasp/synthetic_dataset.h"
#include "testutil/temp_dir.h"

namespace orangesim::orange {
namespace {

TEST(Evaluate, OneResultPerImageAndOnlyAnnotatedImagesCount) {
  testing::TempDir dir;
  grasp::SynthOptions synth;
  synth.images = 3;
  synth.image_size = 128;
  synth.views_per_object = 1;
  grasp::writeSyntheticDataset(dir.path().string(), synth, false);
  grasp::Dataset dataset = grasp::Dataset::open(dir.path().string());
  ASSERT_EQ(dataset.size(), 3u);
  // One image loses its annotations: it is predicted, not scored.
  grasp::writeJacquardGrasps(dataset.samples()[1].grasps, {});
  torch::manual_seed(3);
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
  card.input_size = 64;
  const Model model(card);
  EvaluateOptions o;
  o.progress = false;
  o.threads = 1;
  const ModelEvaluation e = evaluateModel(model, dataset, {2, 0, 1}, o);
  ASSERT_EQ(e.images.size(), 3u);
  EXPECT_EQ(e.images[0].index, 2);
  EXPECT_EQ(e.images[1].index, 0);
  EXPECT_EQ(e.unannotated, 1);
  EXPECT_EQ(e.accuracy.images, 2);
  for (const ImageResult& r : e.images) {
    ASSERT_TRUE(r.best.has_value());  // ORANGE heads always give a best grasp
    EXPECT_GE(r.match.best_iou, 0.0);
    EXPECT_LE(r.match.best_iou, 1.0);
  }
  // The same images scored twice give the same numbers.
  const ModelEvaluation again = evaluateModel(model, dataset, {2, 0, 1}, o);
  EXPECT_EQ(again.images[0].match.best_iou, e.images[0].match.best_iou);
}

}  // namespace
}  // namespace orangesim::orange
