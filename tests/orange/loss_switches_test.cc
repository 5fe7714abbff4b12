// The loss switches: all of the paper's terms on by default, the one not in the paper off, and
// a model card keeps whatever a run set.
#include "orange/loss_switches.h"

#include <gtest/gtest.h>

#include "orange/model.h"
#include "testutil/temp_dir.h"

namespace orangesim::orange {
namespace {

TEST(LossSwitches, ThePapersTermsByDefaultAndTheCardKeepsThem) {
  const LossSwitches s;
  EXPECT_TRUE(s.regression && s.orientation && s.graspability && s.attention);
  EXPECT_FALSE(s.masked_geometry);
  testing::TempDir dir;
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
  card.input_size = 64;
  card.loss.attention = false;
  card.loss.masked_geometry = true;
  Model(card).save(dir.path().string());
  const Model back = Model::load(dir.path().string());
  EXPECT_FALSE(back.card().loss.attention);
  EXPECT_TRUE(back.card().loss.masked_geometry);
  EXPECT_TRUE(back.card().loss.regression);
}

}  // namespace
}  // namespace orangesim::orange
