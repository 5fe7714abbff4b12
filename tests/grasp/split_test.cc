// The object-wise split: no object in two parts, validation apart from test unless the reference
// code's val = test is asked for by name, and clear errors for splits that leave a part empty.
#include "grasp/split.h"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grasp/synthetic_dataset.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

class SplitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SynthOptions o;
    o.images = 50;  // 10 objects of 5 views
    o.image_size = 64;
    writeSyntheticDataset(dir_.path().string(), o, false);
  }
  std::set<std::string> objects(const Dataset& d, const std::vector<int>& part) {
    std::set<std::string> s;
    for (int i : part) s.insert(d.samples()[std::size_t(i)].object);
    return s;
  }
  testing::TempDir dir_;
};

TEST_F(SplitTest, ObjectsFallIntoOnePartEach) {
  const Dataset d = Dataset::open(dir_.path().string());
  const DatasetSplit s = splitByObject(d);
  EXPECT_EQ(s.objects, 10);
  EXPECT_EQ(s.train.size(), 40u);  // 8 objects
  EXPECT_EQ(s.val.size(), 5u);
  EXPECT_EQ(s.test.size(), 5u);
  const auto train = objects(d, s.train), val = objects(d, s.val), test = objects(d, s.test);
  EXPECT_EQ(train.size() + val.size() + test.size(), 10u);
  for (const auto& o : val) EXPECT_EQ(train.count(o) + test.count(o), 0u) << o;
  for (const auto& o : test) EXPECT_EQ(train.count(o), 0u) << o;
  // The sorted object order: the test objects come last.
  EXPECT_LT(*train.rbegin(), *test.begin());
  EXPECT_EQ(s.part("all").size(), 50u);
}

TEST_F(SplitTest, ValidationOnTheTestSetOnlyWhenAskedFor) {
  const Dataset d = Dataset::open(dir_.path().string());
  SplitOptions o;
  o.val_is_test = true;  // the reference code: 90 % train, validate and test on the rest
  const DatasetSplit s = splitByObject(d, o);
  EXPECT_EQ(s.train.size(), 45u);
  EXPECT_EQ(s.val, s.test);
  EXPECT_EQ(s.test.size(), 5u);
  EXPECT_EQ(s.part("all").size(), 50u);
}

TEST_F(SplitTest, SplitsThatLeaveAPartEmptyAreRefused) {
  const Dataset d = Dataset::open(dir_.path().string());
  EXPECT_THAT(testing::errorOf([&] {
                splitByObject(d, {0.95, 0.05, false});
              }),
              ::testing::HasSubstr("every part needs at least one"));
  EXPECT_THAT(testing::errorOf([&] {
                splitByObject(d, {0.8, 0.4, false});
              }),
              ::testing::HasSubstr("sum to at most 1"));
  EXPECT_THAT(testing::errorOf([&] { splitByObject(d).part("holdout"); }),
              ::testing::HasSubstr("use train, val, test or all"));
}

}  // namespace
}  // namespace orangesim::grasp
