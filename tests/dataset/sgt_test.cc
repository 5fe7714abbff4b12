// The simulated grasp test: the oracle's grasps, replayed from the scene files, succeed; a method
// that proposes nothing fails every image; an image without a scene file is an error; the table
// gives the rate overall and per family; the records read back as written.
#include "dataset/sgt.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "dataset/dataset_generation.h"
#include "grasp/synthetic_dataset.h"
#include "proposers/recorded.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"
#include "tiny_set.h"

namespace orangesim::dataset {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

class Sgt : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    testing::makeTinySet(*dir_ / "d", kRoot, 6, {2});
  }
  static void TearDownTestSuite() { delete dir_; }
  static testing::TempDir* dir_;
};
testing::TempDir* Sgt::dir_ = nullptr;

SgtOptions allOf(const grasp::Dataset& d) {
  SgtOptions o;
  for (std::size_t i = 0; i < d.size(); ++i) o.indices.push_back(int(i));
  o.progress = false;
  return o;
}

TEST_F(Sgt, TheOraclesGraspsSucceedAgain) {
  const grasp::Dataset d = grasp::Dataset::open(*dir_ / "d");
  const SgtSummary s = runSgt(d, kRoot, allOf(d), proposers::AnnotationProposer(d));
  ASSERT_EQ(s.records.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const SgtRecord& r = s.records[i];
    EXPECT_EQ(r.proposed, !d.grasps(i).empty());
    if (r.proposed) {
      EXPECT_TRUE(r.success) << r.image << ": " << r.reason;
    }
  }
  EXPECT_EQ(int(s.by_family.size()), 2);
}

TEST_F(Sgt, NothingProposedFailsEveryImage) {
  const grasp::Dataset d = grasp::Dataset::open(*dir_ / "d");
  const proposers::ScriptedProposer none(
      [](const trial::DepthView&) { return std::vector<grasp::DecodedGrasp>{}; }, "none");
  const SgtSummary s = runSgt(d, kRoot, allOf(d), none);
  EXPECT_EQ(s.successes, 0);
  EXPECT_DOUBLE_EQ(s.rate(), 0);
  for (const SgtRecord& r : s.records) EXPECT_EQ(r.reason, "no grasp");
  const std::string table = sgtTable(s, "none");
  EXPECT_THAT(table, ::testing::HasSubstr("| all | 2 | 0 | 0.0 % |"));
}

// A proposer whose best grasp lies on the bare plane (nothing for the pads to reach down) and whose
// second is the first annotated one: the paper's test executes the best and fails to place it;
// --first-placeable passes over it and executes the second.
TEST_F(Sgt, FirstPlaceablePassesOverAGraspThatCannotBePlaced) {
  const grasp::Dataset d = grasp::Dataset::open(*dir_ / "d");
  int image = -1;
  for (std::size_t i = 0; i < d.size() && image < 0; ++i)
    if (!d.grasps(i).empty()) image = int(i);
  ASSERT_GE(image, 0);
  const grasp::GraspRect annotated = d.grasps(std::size_t(image)).front();
  const proposers::ScriptedProposer script(
      [&](const trial::DepthView&) {
        grasp::DecodedGrasp on_the_plane, second;
        on_the_plane.rect = annotated;
        on_the_plane.rect.center = {2, 2};  // a corner of the 128 px image: the bare plane
        on_the_plane.score = 2;
        second.rect = annotated;
        second.score = 1;
        return std::vector<grasp::DecodedGrasp>{on_the_plane, second};
      },
      "scripted");
  SgtOptions o;
  o.indices = {image};
  o.progress = false;
  const SgtSummary best = runSgt(d, kRoot, o, script);
  EXPECT_FALSE(best.records.at(0).success);
  EXPECT_THAT(best.records.at(0).reason, ::testing::HasSubstr("cannot reach down"));
  o.first_placeable = true;
  const SgtSummary placeable = runSgt(d, kRoot, o, script);
  EXPECT_TRUE(placeable.records.at(0).success) << placeable.records.at(0).reason;
  EXPECT_EQ(placeable.records.at(0).rank, 1);
}

// What writeSgtFiles writes reads back to the same summary; a line of anything else is an error
// naming the file and line.
TEST(SgtFiles, RecordsReadBackAsWritten) {
  testing::TempDir dir;
  SgtSummary s;
  s.records = {{"0_a", "box", true, true, "success"},
               {"0_b", "mug", true, false, "dropped"},
               {"0_c", "mug", false, false, "no grasp"}};
  s.successes = 1;
  writeSgtFiles(dir / "out", s, "table\n");
  const SgtSummary back = readSgtRecords(dir / "out/sgt.jsonl");
  ASSERT_EQ(back.records.size(), 3u);
  EXPECT_EQ(back.successes, 1);
  EXPECT_EQ(back.records[1].reason, "dropped");
  EXPECT_FALSE(back.records[2].proposed);
  EXPECT_EQ(back.records[0].rank, 0);
  EXPECT_EQ(back.by_family.at("mug"), std::make_pair(0, 2));
  EXPECT_EQ(testing::readFile(dir / "out/sgt.md"), "table\n");
  testing::writeFile(dir / "bad.jsonl",
                     testing::readFile(dir / "out/sgt.jsonl") + "{\"image\": 3}\n");
  EXPECT_THAT(testing::errorOf([&] { readSgtRecords(dir / "bad.jsonl"); }),
              ::testing::HasSubstr("bad.jsonl:4: not an SGT record"));
}

TEST(SgtFiles, AnImageWithoutASceneFileIsAnError) {
  testing::TempDir dir;
  grasp::writeSyntheticDataset(
      dir / "s",
      [] {
        grasp::SynthOptions o;
        o.images = 1;
        o.image_size = 64;
        return o;
      }(),
      false);
  const grasp::Dataset d = grasp::Dataset::open(dir / "s");
  EXPECT_THAT(
      testing::errorOf([&] { runSgt(d, kRoot, allOf(d), proposers::AnnotationProposer(d)); }),
      ::testing::HasSubstr("no scene file"));
}

}  // namespace
}  // namespace orangesim::dataset
