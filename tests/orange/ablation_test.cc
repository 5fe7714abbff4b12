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
  testing::writeFile(dir / "c.yaml", "dataset: d\nout: o\n");
  EXPECT_THAT(testing::errorOf([&] { loadAblationPlan(dir / "c.yaml"); }),
              ::testing::HasSubstr("no variants"));
}

}  // namespace
}  // namespace orangesim::orange
