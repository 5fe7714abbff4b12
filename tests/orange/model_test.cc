// Model files: weights and card round-trip bit-exactly; a card that does not fit its weights is
// reported with what differs.
#include "orange/model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "orange/detail_model.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::orange {
namespace {

ModelCard card(Backbone backbone, int bins) {
  ModelCard c;
  c.network = {backbone, Heads::kOrange, bins, 8};
  c.input_size = 64;
  c.input_crop = 200;
  c.input_extent = 0.25;          // kept too
  c.loss.masked_geometry = true;  // not the default, so that the round trip shows it is kept
  c.training_data = "unit test";
  c.scores = {{"iou_0.25", 0.5}};
  return c;
}

// A network trained channels last (as the trainer does) is saved NCHW and loads the same.
TEST(Model, SaveAndLoadRoundTripBitExactly) {
  for (Backbone b : {Backbone::kGgCnn2, Backbone::kUNet})
    for (bool channels_last : {false, true}) {
      SCOPED_TRACE(channels_last ? "channels last" : "NCHW");
      testing::TempDir dir;
      torch::manual_seed(3);
      Model original(card(b, 3));
      if (channels_last) original.impl().network->useChannelsLast();
      // Move the batch-norm running statistics away from their initial values.
      original.impl().network->train();
      original.impl().network->forward(torch::randn({2, 1, 64, 64}));
      original.save(dir / "m");
      const Model loaded = Model::load(dir / "m");
      // The saved card is the model's, with the weights' checksum added.
      nlohmann::json expected = original.card().toJson();
      expected["weights_fnv1a"] = loaded.card().weights_digest;
      EXPECT_EQ(loaded.card().toJson(), expected);
      EXPECT_EQ(loaded.card().weights_digest.size(), 16u);
      EXPECT_TRUE(loaded.card().loss.masked_geometry);
      EXPECT_DOUBLE_EQ(loaded.card().input_extent, 0.25);
      auto a = original.impl().network->named_parameters();
      auto c = loaded.impl().network->named_parameters();
      ASSERT_EQ(a.size(), c.size());
      for (const auto& p : a) {
        EXPECT_TRUE(torch::equal(p.value(), c[p.key()])) << p.key();
        EXPECT_TRUE(c[p.key()].is_contiguous()) << p.key();
      }
      auto ab = original.impl().network->named_buffers();
      auto cb = loaded.impl().network->named_buffers();
      for (const auto& p : ab) EXPECT_TRUE(torch::equal(p.value(), cb[p.key()])) << p.key();
      original.impl().network->eval();
      loaded.impl().network->eval();
      torch::NoGradGuard no_grad;
      const torch::Tensor x = torch::randn({1, 1, 64, 64});
      const torch::Tensor q = original.impl().network->forward(x).quality;
      const torch::Tensor q_loaded = loaded.impl().network->forward(x).quality;
      // The same arithmetic in another order where the layouts differ.
      if (channels_last)
        EXPECT_LT((q - q_loaded).abs().max().item<float>(), 1e-4 * q.abs().max().item<float>());
      else
        EXPECT_TRUE(torch::equal(q, q_loaded));
    }
}

TEST(Model, CardThatDoesNotFitTheWeightsIsNamed) {
  testing::TempDir dir;
  Model(card(Backbone::kGgCnn2, 3)).save(dir / "m");
  // Edit the card to claim 6 bins: the heads' weights no longer fit.
  nlohmann::json j;
  std::ifstream(dir / "m/card.json") >> j;
  j["bins"] = 6;
  std::ofstream(dir / "m/card.json") << j.dump();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "m"); }),
              ::testing::HasSubstr("'heads.maps.weight' is [16, 16, 1, 1] but the card "
                                   "(ggcnn2, orange maps, 6 bins) needs [31, 16, 1, 1]"));
  j["bins"] = 3;
  j["input_extent_m"] = -0.2;
  std::ofstream(dir / "m/card.json") << j.dump();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "m"); }),
              ::testing::HasSubstr("input_extent_m must be 0"));
  j["bins"] = 6;
  j["input_extent_m"] = 0.2;
  j["backbone"] = "unet";
  std::ofstream(dir / "m/card.json") << j.dump();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "m"); }), ::testing::HasSubstr("has no '"));
  j.erase("bins");
  std::ofstream(dir / "m/card.json") << j.dump();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "m"); }),
              ::testing::HasSubstr("card.json: the model card has no 'bins'"));
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "nothing"); }),
              ::testing::HasSubstr("no model card"));
  // A scale that would give negative openings is refused by name.
  j = nlohmann::json();
  Model(card(Backbone::kGgCnn2, 3)).save(dir / "w");
  std::ifstream(dir / "w/card.json") >> j;
  j["width_scale"] = -1;
  std::ofstream(dir / "w/card.json") << j.dump();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "w"); }),
              ::testing::HasSubstr("card.json: width_scale must be in (0, 10000]"));
  ModelCard odd = card(Backbone::kUNet, 3);
  odd.input_size = 100;
  EXPECT_THAT(testing::errorOf([&] { Model m(odd); }),
              ::testing::HasSubstr("input size 100 px must be a multiple of 16 for unet"));
}

// The card carries the weights' checksum: flipped bytes in model.pt are an error naming the
// file, not a model that loads and scores half as well.
TEST(Model, DamagedWeightsAreRefusedByTheirChecksum) {
  testing::TempDir dir;
  Model(card(Backbone::kGgCnn2, 3)).save(dir / "m");
  nlohmann::json j;
  std::ifstream(dir / "m/card.json") >> j;
  ASSERT_EQ(j.at("weights_fnv1a").get<std::string>().size(), 16u);
  EXPECT_NO_THROW(Model::load(dir / "m"));
  std::fstream weights(dir / "m/model.pt", std::ios::in | std::ios::out | std::ios::binary);
  weights.seekp(-200, std::ios::end);
  for (int i = 0; i < 200; ++i) weights.put(char(0x5a));
  weights.close();
  EXPECT_THAT(testing::errorOf([&] { Model::load(dir / "m"); }),
              ::testing::HasSubstr("model.pt: its checksum"));
  // The shipped models carry theirs.
  for (const char* shipped : {"default", "robot_table"})
    EXPECT_NO_THROW(Model::load(std::string(ORANGESIM_SOURCE_DIR) + "/models/" + shipped))
        << shipped;
}

}  // namespace
}  // namespace orangesim::orange
