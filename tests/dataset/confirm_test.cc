// Confirming a generated set: a move of nothing replays every grasp to its success, so every line
// is kept and the set reads back as the source; moved grasps keep a subset of the lines; the
// moves are the size asked for and the same for the same seed; a folder of another run is refused
// and --resume goes on with its own.
#include "dataset/confirm.h"

#include <cmath>
#include <fstream>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/units.h"
#include "dataset/dataset_generation.h"
#include "dataset/sgt.h"
#include "grasp/dataset.h"
#include "grasp/jacquard.h"
#include "proposers/recorded.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"
#include "tiny_set.h"

namespace orangesim::dataset {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

TEST(ConfirmMove, IsTheJitterAtItsDepthAndTurnsEitherWay) {
  grasp::GraspRect rect;
  rect.center = {60, 50};
  rect.angle = 0.3;
  Rng rng = streamRng(imageSeed(7, "0_00000_box"), 0);
  std::set<int> signs;
  for (int i = 0; i < 20; ++i) {
    const grasp::GraspRect moved = jitteredRect(rect, 0.5, 500, 0.002, 0.05, rng);
    // 2 mm at 0.5 m through a 500 px focal length: 2 px.
    EXPECT_NEAR(std::hypot(moved.center.row - 60, moved.center.col - 50), 2.0, 1e-9);
    EXPECT_NEAR(std::abs(moved.angle - 0.3), 0.05, 1e-12);
    signs.insert(moved.angle > 0.3 ? 1 : -1);
  }
  EXPECT_EQ(signs.size(), 2u);
  EXPECT_EQ(imageSeed(7, "a"), imageSeed(7, "a"));
  EXPECT_NE(imageSeed(7, "a"), imageSeed(7, "b"));
  EXPECT_NE(imageSeed(7, "a"), imageSeed(8, "a"));
}

class Confirm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    testing::makeTinySet(*dir_ / "d", kRoot, 8, {2, 4});
  }
  static void TearDownTestSuite() { delete dir_; }
  static ConfirmOptions optionsTo(const std::string& name) {
    ConfirmOptions o;
    o.dataset = *dir_ / "d";
    o.out = *dir_ / name;
    o.progress = false;
    return o;
  }
  static std::vector<std::string> linesOf(const std::string& path) {
    std::vector<std::string> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  static testing::TempDir* dir_;
};
testing::TempDir* Confirm::dir_ = nullptr;

TEST_F(Confirm, WithoutAMoveEveryGraspHoldsAgain) {
  ConfirmOptions o = optionsTo("still");
  o.jitter = 0;
  o.turn = 0;
  const ConfirmSummary s = confirmDataset(o, kRoot);
  const grasp::Dataset source = grasp::Dataset::open(o.dataset);
  const grasp::Dataset confirmed = grasp::Dataset::open(o.out);
  ASSERT_EQ(confirmed.size(), source.size());
  ASSERT_GT(s.lines, 0);
  EXPECT_EQ(s.kept, s.lines);
  EXPECT_EQ(s.trials, s.lines);
  for (std::size_t i = 0; i < source.size(); ++i) {
    EXPECT_EQ(confirmed.samples()[i].name, source.samples()[i].name);
    EXPECT_EQ(linesOf(confirmed.samples()[i].grasps), linesOf(source.samples()[i].grasps));
    EXPECT_EQ(cv::norm(confirmed.depth(i), source.depth(i), cv::NORM_INF), 0.0);
  }
}

TEST_F(Confirm, MovedGraspsKeepASubsetAndTheSameSeedTheSameOne) {
  ConfirmOptions o = optionsTo("moved");
  o.jitter = 0.004;
  o.turn = degreesToRadians(8);
  const ConfirmSummary s = confirmDataset(o, kRoot);
  EXPECT_LE(s.kept, s.lines);
  EXPECT_EQ(s.images, 2);
  ConfirmOptions again = o;
  again.out = *dir_ / "moved_again";
  const ConfirmSummary t = confirmDataset(again, kRoot);
  EXPECT_EQ(t.kept, s.kept);
  const grasp::Dataset source = grasp::Dataset::open(o.dataset);
  const grasp::Dataset confirmed = grasp::Dataset::open(o.out);
  const grasp::Dataset confirmed_again = grasp::Dataset::open(again.out);
  for (std::size_t i = 0; i < source.size(); ++i) {
    const std::vector<std::string> from = linesOf(source.samples()[i].grasps);
    const std::vector<std::string> kept = linesOf(confirmed.samples()[i].grasps);
    for (const std::string& line : kept) EXPECT_THAT(from, ::testing::Contains(line));
    EXPECT_EQ(kept, linesOf(confirmed_again.samples()[i].grasps));
  }
  EXPECT_EQ(linesOf(o.out + "/confirm_log.jsonl").size(), 2u);
}

TEST_F(Confirm, AnotherRunsFolderIsRefusedAndResumeGoesOn) {
  ConfirmOptions o = optionsTo("resumed");
  confirmDataset(o, kRoot);
  EXPECT_THAT(testing::errorOf([&] { confirmDataset(o, kRoot); }),
              ::testing::HasSubstr("pass --resume"));
  o.resume = true;
  const ConfirmSummary s = confirmDataset(o, kRoot);
  EXPECT_EQ(s.resumed, 2);
  ConfirmOptions other = o;
  other.jitter = 0.001;
  EXPECT_THAT(testing::errorOf([&] { confirmDataset(other, kRoot); }),
              ::testing::HasSubstr("other options"));
  ConfirmOptions onto_itself = o;
  onto_itself.out = o.dataset;
  EXPECT_THAT(testing::errorOf([&] { confirmDataset(onto_itself, kRoot); }),
              ::testing::HasSubstr("another folder than the source"));
}

// The SGT's moved grasps: the same seed gives the same records.
TEST_F(Confirm, TheSgtsMovedGraspsAreTheSameForTheSameSeed) {
  const grasp::Dataset d = grasp::Dataset::open(*dir_ / "d");
  SgtOptions o;
  o.indices = {0, 1};
  o.progress = false;
  o.jitter = 0.003;
  o.turn = degreesToRadians(5);
  const proposers::AnnotationProposer oracle(d);
  const SgtSummary a = runSgt(d, kRoot, o, oracle);
  const SgtSummary b = runSgt(d, kRoot, o, oracle);
  ASSERT_EQ(a.records.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(a.records[i].reason, b.records[i].reason);
}

}  // namespace
}  // namespace orangesim::dataset
