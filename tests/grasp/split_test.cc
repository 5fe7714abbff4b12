// The object-wise split: no object in two parts, validation apart from test unless the reference
// code's val = test is asked for by name, and clear errors for splits that leave a part empty.
#include "grasp/split.h"

#include <filesystem>
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "grasp/synthetic_dataset.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::grasp {
namespace {

namespace fs = std::filesystem;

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

// Two sets in one tree, the second begun where the first ends (dataset generate --first-object):
// each is split on its own, so each part holds the same share of both. Sorted as one, the second
// set's objects would all have been validation and test objects.
TEST(Split, EachSetOfATreeIsSplitOnItsOwn) {
  testing::TempDir dir;
  for (int k = 0; k < 20; ++k) {
    const std::string object = fmt::format("{:05d}_box", k);
    const fs::path folder = dir.path() / (k < 10 ? "plane" : "table") / object;
    fs::create_directories(folder);
    for (int view = 0; view < 2; ++view)
      testing::writeFile(folder / fmt::format("{}_{}_grasps.txt", view, object), "1;2;3;4;5\n");
  }
  const Dataset d = Dataset::open(dir.path().string());
  ASSERT_EQ(d.size(), 40u);
  const DatasetSplit s = splitByObject(d);
  EXPECT_EQ(s.objects, 20);
  std::map<std::string, std::set<std::string>> parts;  // object -> the parts it is in
  for (const auto& [name, part] :
       {std::pair{"train", &s.train}, std::pair{"val", &s.val}, std::pair{"test", &s.test}}) {
    int table = 0;
    for (int i : *part) {
      const Sample& x = d.samples()[std::size_t(i)];
      table += x.grasps.find("/table/") != std::string::npos;
      parts[x.object].insert(name);
    }
    EXPECT_EQ(2 * table, int(part->size())) << name;  // half of each part from each set
  }
  EXPECT_EQ(s.train.size(), 32u);  // 8 objects of each set, 2 images each
  EXPECT_EQ(s.test.size(), 4u);
  EXPECT_EQ(parts.size(), 20u);
  for (const auto& [object, in] : parts) EXPECT_EQ(in.size(), 1u) << object;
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
