// The ablation plan: base keys apply to every variant, a variant overrides them, the paper's
// figures ride along, and a typo is an error naming the file and the key.
#include "orange/ablation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::orange {
namespace {

TEST(Ablation, VariantsOverrideTheBase) {
  testing::TempDir dir;
  testing::writeFile(dir / "plan.yaml", R"(dataset: data
out: results/ablation
base: {backbone: unet, size: 160, epochs: 4, split: [0.7, 0.15], precision: bf16}
variants:
  full: {paper_iou_25: 94.71, paper_iou_30: 92.65}
  regression_only: {orientation: false, graspability: false, attention: false, masked_geometry: true}
  bins_6: {bins: 6, jaw: largest, soft_quality: false}
  ggcnn_maps: {maps: ggcnn, backbone: ggcnn2}
)");
  const AblationPlan plan = loadAblationPlan(dir / "plan.yaml");
  ASSERT_EQ(plan.variants.size(), 4u);
  const AblationVariant& full = plan.variants[0];
  EXPECT_EQ(full.train.precision, Precision::kBFloat16);
  EXPECT_EQ(full.name, "full");
  EXPECT_EQ(full.train.out, "results/ablation/full");
  EXPECT_EQ(full.train.card.network.backbone, Backbone::kUNet);
  EXPECT_EQ(full.train.card.input_size, 160);
  EXPECT_DOUBLE_EQ(full.train.card.width_scale, 75.0);  // 150 px at 320, scaled to 160
  EXPECT_EQ(full.train.schedule.epochs, 4);
  EXPECT_DOUBLE_EQ(full.train.split.train, 0.7);
  EXPECT_DOUBLE_EQ(*full.paper_25, 94.71);
  const LossSwitches& r = plan.variants[1].train.card.loss;
  EXPECT_TRUE(r.regression);
  EXPECT_FALSE(r.orientation || r.graspability || r.attention);
  EXPECT_TRUE(r.masked_geometry);
  EXPECT_FALSE(full.train.card.loss.masked_geometry);
  EXPECT_FALSE(plan.variants[1].paper_25.has_value());
  const ModelCard& six = plan.variants[2].train.card;
  EXPECT_EQ(six.network.bins, 6);
  EXPECT_EQ(six.jaw, grasp::JawChoice::kLargest);
  EXPECT_FALSE(six.soft_quality);
  EXPECT_EQ(plan.variants[3].train.card.network.heads, Heads::kGgCnn);
  EXPECT_EQ(plan.variants[3].train.card.network.backbone, Backbone::kGgCnn2);
}

// A comparison of models: the crop by metres, the depth trained on, seeds grouped, the SGT's size;
// the table gives the SGT column and each group's mean and spread over its seeds.
TEST(Ablation, GroupsOfSeedsAndTheSgtColumn) {
  testing::TempDir dir;
  testing::writeFile(dir / "plan.yaml", R"(dataset: data
out: out
sgt_images: 200
base: {extent: 0.24, depth: stereo}
variants:
  ggcnn2_s1: {group: ggcnn2}
  ggcnn2_s2: {group: ggcnn2, seed: 2}
  unet: {backbone: unet, depth: perfect}
)");
  const AblationPlan plan = loadAblationPlan(dir / "plan.yaml");
  EXPECT_EQ(plan.sgt_images, 200);
  ASSERT_EQ(plan.variants.size(), 3u);
  EXPECT_DOUBLE_EQ(plan.variants[0].train.card.input_extent, 0.24);
  EXPECT_EQ(plan.variants[0].train.card.input_depth, grasp::DepthSource::kStereo);
  EXPECT_EQ(plan.variants[2].train.card.input_depth, grasp::DepthSource::kPerfect);
  EXPECT_EQ(plan.variants[1].group, "ggcnn2");
  EXPECT_EQ(plan.variants[1].train.seed, 2u);
  EXPECT_EQ(plan.variants[2].group, "unet");

  std::vector<AblationRow> rows(3);
  const double iou[] = {0.80, 0.90, 0.70}, sgt[] = {0.50, 0.70, 0.40};
  for (std::size_t i = 0; i < 3; ++i) {
    rows[i].name = plan.variants[i].name;
    rows[i].group = plan.variants[i].group;
    rows[i].test_accuracy = {iou[i], 0, 0};
    rows[i].sgt = sgt[i];
  }
  const std::string table = ablationTable(plan, rows, 0.95, 0.7);
  EXPECT_THAT(table, ::testing::HasSubstr("| SGT (%, 200 images) |"));
  EXPECT_THAT(table,
              ::testing::HasSubstr("| unet | 70.00 | 0.00 | 0.00 | 0 | 0 | – | – | 40.00 |\n"));
  EXPECT_THAT(table,
              ::testing::HasSubstr("oracle): 95.00 % replayed as annotated, 70.00 % moved 10 um"));
  // Mean and sample standard deviation of 0.8 and 0.9 (0.0707), of 0.5 and 0.7 (0.1414).
  EXPECT_THAT(table, ::testing::HasSubstr("| ggcnn2 | 2 | 85.00 ± 7.07 | 60.00 ± 14.14 |"));
  EXPECT_THAT(table, ::testing::Not(::testing::HasSubstr("| unet | 1 |")));
}

// The shipped comparison of networks and bins (issue 20's item 3) loads as its comments say.
TEST(Ablation, TheShippedModelComparisonLoads) {
  const AblationPlan plan =
      loadAblationPlan(std::string(ORANGESIM_SOURCE_DIR) + "/experiments/model_comparison.yaml");
  EXPECT_EQ(plan.sgt_images, 1000);
  ASSERT_EQ(plan.variants.size(), 8u);
  for (const AblationVariant& v : plan.variants) {
    EXPECT_DOUBLE_EQ(v.train.card.input_extent, 0.24) << v.name;
    EXPECT_EQ(v.train.card.input_depth, grasp::DepthSource::kStereo) << v.name;
    EXPECT_EQ(v.train.schedule.epochs, 4) << v.name;
    EXPECT_TRUE(v.train.card.loss.masked_geometry) << v.name;
  }
  EXPECT_EQ(plan.variants[3].train.card.network.backbone, Backbone::kUNet);
  EXPECT_EQ(plan.variants[4].train.card.network.unet_width, 32);
  EXPECT_EQ(plan.variants[7].group, "ggcnn_maps");
  EXPECT_EQ(plan.variants[7].train.seed, 3u);
}

TEST(Ablation, TyposAndBadValuesAreNamed) {
  testing::TempDir dir;
  testing::writeFile(dir / "a.yaml", "dataset: d\nout: o\nvariants:\n  x: {bin: 6}\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "a.yaml"); }),
              ::testing::HasSubstr("unknown key 'variants.x.bin'"));
  testing::writeFile(dir / "b.yaml", "dataset: d\nout: o\nvariants:\n  x: {jaw: medium}\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "b.yaml"); }),
              ::testing::HasSubstr("use smallest or largest, not 'medium'"));
  testing::writeFile(dir / "p.yaml",
                     "dataset: d\nout: o\nbase: {precision: fp16}\nvariants:\n  x: {}\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "p.yaml"); }),
              ::testing::HasSubstr("unknown precision 'fp16'"));
  testing::writeFile(dir / "d.yaml", "dataset: d\nout: o\nvariants:\n  x: {depth: sonar}\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "d.yaml"); }),
              ::testing::HasSubstr("sonar"));
  testing::writeFile(dir / "c.yaml", "dataset: d\nout: o\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "c.yaml"); }),
              ::testing::HasSubstr("no variants"));
}

}  // namespace
}  // namespace orangesim::orange
