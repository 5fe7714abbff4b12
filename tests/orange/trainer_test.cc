// The trainer on a small synthetic dataset at S = 32: a log line per epoch, the best model and a
// checkpoint on disk, a resumed run that ends with the same weights as an uninterrupted one, an
// occupied output folder refused, and the evaluation of the trained model on its test split.
#include "orange/trainer.h"

#include "orange/detail_batches.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grasp/synthetic_dataset.h"
#include "orange/detail_model.h"
#include "orange/evaluate.h"
#include "orange/precision.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::orange {
namespace {

class TrainerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new testing::TempDir;
    grasp::SynthOptions o;
    o.images = 40;  // 8 objects: 6 train, 1 val, 1 test
    o.image_size = 128;
    o.max_objects = 1;
    grasp::writeSyntheticDataset(data_->path().string(), o, false);
  }
  static void TearDownTestSuite() { delete data_; }

  TrainOptions options(const std::string& out, int epochs) const {
    TrainOptions o;
    o.dataset = data_->path().string();
    o.out = out;
    o.card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
    o.card.input_size = 32;
    o.card.width_scale = 150.0 * 32 / 320;
    o.schedule.epochs = epochs;
    o.threads = 2;
    o.progress = false;
    return o;
  }

  static std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }

  static testing::TempDir* data_;
  testing::TempDir out_;
};
testing::TempDir* TrainerTest::data_ = nullptr;

TEST_F(TrainerTest, LogsEveryEpochAndKeepsTheBestModel) {
  const TrainSummary s = train(options(out_ / "m", 2));
  EXPECT_EQ(s.epochs_run, 2);
  EXPECT_EQ(s.train_images, 30);
  EXPECT_EQ(s.val_images, 5);
  EXPECT_EQ(s.test_images, 5);
  EXPECT_EQ(s.stop_reason, "2 epochs done");
  const auto log = lines(out_ / "m/train_log.jsonl");
  ASSERT_EQ(log.size(), 2u);
  const nlohmann::json first = nlohmann::json::parse(log[0]);
  for (const char* key : {"train_loss", "val_loss", "val_iou_0.25", "images_per_second", "rate"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_GT(first["train_loss"].get<double>(), 0);
  const Model best = Model::load(out_ / "m");
  EXPECT_EQ(best.card().scores["epoch"].get<int>(), s.best_epoch);
  EXPECT_DOUBLE_EQ(best.card().scores["val_loss"].get<double>(), s.best_val_loss);
  EXPECT_THAT(best.card().training_data, ::testing::HasSubstr("30 train / 5 val / 5 test"));
  // The card names the data so that it can be made again elsewhere, not by this machine's path.
  EXPECT_THAT(best.card().training_data,
              ::testing::Not(::testing::HasSubstr(data_->path().parent_path().string())));
  // The output folder now holds a model: a second run must not overwrite it.
  EXPECT_THAT(testing::errorOf([&] { train(options(out_ / "m", 2)); }),
              ::testing::HasSubstr("already holds a model; pass --resume"));
  // Its test split scores 5 images.
  const grasp::Dataset d = grasp::Dataset::open(data_->path().string());
  EvaluateOptions eval;
  eval.progress = false;
  const ModelEvaluation e = evaluateModel(best, d, grasp::splitByObject(d).test, eval);
  EXPECT_EQ(e.accuracy.images, 5);
  EXPECT_EQ(e.images.size(), 5u);
  // In bf16 the same grasps come out, give or take a pixel of the 32 px maps (4 image pixels).
  // (An AVX2-only CPU has no bf16 convolution in oneDNN: there it stays fp32.)
  if (cpuRunsBf16()) eval.precision = Precision::kBFloat16;
  const ModelEvaluation e16 = evaluateModel(best, d, grasp::splitByObject(d).test, eval);
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_EQ(e.images[i].best.has_value(), e16.images[i].best.has_value());
    if (!e.images[i].best) continue;
    EXPECT_NEAR(e.images[i].best->center.row, e16.images[i].best->center.row, 4.01);
    EXPECT_NEAR(e.images[i].best->center.col, e16.images[i].best->center.col, 4.01);
    EXPECT_NEAR(e.images[i].score, e16.images[i].score, 0.05);
  }
  // An image without annotations (a simulated view where no grasp held) is predicted but not
  // scored: it cannot be a hit, and counting it a miss would cap the accuracy.
  const std::string copy = out_ / "unannotated";
  std::filesystem::copy(data_->path(), copy, std::filesystem::copy_options::recursive);
  const grasp::Dataset with_empty = grasp::Dataset::open(copy);
  const int first_test = grasp::splitByObject(with_empty).test.front();
  std::ofstream(with_empty.samples()[std::size_t(first_test)].grasps, std::ios::trunc);
  const ModelEvaluation partly =
      evaluateModel(best, grasp::Dataset::open(copy), grasp::splitByObject(d).test, eval);
  EXPECT_EQ(partly.accuracy.images, 4);
  EXPECT_EQ(partly.unannotated, 1);
  EXPECT_EQ(partly.images.size(), 5u);
}

TEST_F(TrainerTest, ResumingGivesTheWeightsOfOneUninterruptedRun) {
  train(options(out_ / "straight", 3));
  train(options(out_ / "resumed", 1));
  TrainOptions more = options(out_ / "resumed", 3);
  more.resume = true;
  const TrainSummary s = train(more);
  EXPECT_EQ(s.epochs_run, 2);
  EXPECT_EQ(lines(out_ / "resumed/train_log.jsonl").size(), 3u);
  const Model a = Model::load(out_ / "straight/checkpoint");
  const Model b = Model::load(out_ / "resumed/checkpoint");
  auto pa = a.impl().network->named_parameters();
  auto pb = b.impl().network->named_parameters();
  for (const auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
  // It has had its 3 epochs: resuming it again asks for more.
  EXPECT_THAT(testing::errorOf([&] { train(more); }),
              ::testing::HasSubstr("it has trained 3 epochs already; ask for more"));
  EXPECT_THAT(testing::errorOf([&] {
                TrainOptions o = options(out_ / "nothing", 1);
                o.resume = true;
                train(o);
              }),
              ::testing::HasSubstr("nothing to resume"));
}

// bf16 training (autocast over float weights) resumes bit-exactly too, learns, records its
// precision in the card, and is not resumed in another precision by mistake.
TEST_F(TrainerTest, Bf16TrainingResumesInBf16Only) {
  TrainOptions straight = options(out_ / "straight", 2);
  straight.precision = Precision::kBFloat16;
  train(straight);
  TrainOptions first = options(out_ / "resumed", 1);
  first.precision = Precision::kBFloat16;
  train(first);
  TrainOptions more = options(out_ / "resumed", 2);
  more.resume = true;
  EXPECT_THAT(testing::errorOf([&] { train(more); }),
              ::testing::HasSubstr("its training ran in bf16; resume it with --precision bf16"));
  more.precision = Precision::kBFloat16;
  train(more);
  const Model a = Model::load(out_ / "straight/checkpoint");
  const Model b = Model::load(out_ / "resumed/checkpoint");
  EXPECT_EQ(a.card().options.at("precision"), "bf16");
  auto pa = a.impl().network->named_parameters();
  auto pb = b.impl().network->named_parameters();
  for (const auto& p : pa) {
    EXPECT_EQ(p.value().scalar_type(), torch::kFloat) << p.key();
    EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
  }
  const auto log = lines(out_ / "straight/train_log.jsonl");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_LT(nlohmann::json::parse(log[1]).at("train_loss").get<double>(),
            nlohmann::json::parse(log[0]).at("train_loss").get<double>());
}

TEST_F(TrainerTest, WarmStartNeedsAFittingModel) {
  EXPECT_EQ(trainingState(out_ / "base", 1), TrainingState::kNone);
  train(options(out_ / "base", 1));
  // What the ablation asks before it trains: over after its 1 epoch, resumable for 3.
  EXPECT_EQ(trainingState(out_ / "base", 1), TrainingState::kFinished);
  EXPECT_EQ(trainingState(out_ / "base", 3), TrainingState::kUnfinished);
  TrainOptions o = options(out_ / "other", 1);
  o.card.network.bins = 6;
  o.init_from = out_ / "base";
  EXPECT_THAT(testing::errorOf([&] { train(o); }),
              ::testing::HasSubstr("'heads.maps.weight' is [16, 16, 1, 1] but this model"));
  o.card.network.bins = 3;
  train(o);
  EXPECT_EQ(Model::load(out_ / "other").card().options["init_from"], out_ / "base");
}

}  // namespace
}  // namespace orangesim::orange

namespace orangesim::orange {
namespace {

TEST(DatasetDescription, NamesTheFolderAndTheOptionsThatMakeIt) {
  testing::TempDir dir;
  testing::writeFile(dir / "sim/generation.json", R"({"seed": 7, "views": 2})");
  const std::string d = internal::datasetDescription(dir / "sim");
  EXPECT_THAT(d, ::testing::HasSubstr("sim, made by `orangesim dataset generate` with"));
  EXPECT_THAT(d, ::testing::HasSubstr("\"seed\":7"));
  EXPECT_THAT(d, ::testing::Not(::testing::HasSubstr(dir.path().string())));
  EXPECT_EQ(internal::datasetDescription(dir / "cornell/"), "cornell");
  // A tree of two sets: each with its options.
  testing::writeFile(dir / "both/plane/generation.json", R"({"seed": 1})");
  testing::writeFile(dir / "both/table/generation.json", R"({"seed": 1, "table": 1.0})");
  EXPECT_EQ(internal::datasetDescription(dir / "both"),
            "both, the sets plane, made by `orangesim dataset generate` with {\"seed\":1}; table, "
            "made by `orangesim dataset generate` with {\"seed\":1,\"table\":1.0}");
}

}  // namespace
}  // namespace orangesim::orange
