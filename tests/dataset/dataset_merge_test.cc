#include "dataset/dataset_merge.h"

#include <filesystem>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "dataset/tiny_set.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::dataset {
namespace {

namespace fs = std::filesystem;
using orangesim::testing::errorOf;
using orangesim::testing::makeTinySet;
using orangesim::testing::readFile;
using orangesim::testing::TempDir;
using ::testing::HasSubstr;

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// Every file of a set below its object folders, with its contents; a scene file's contents are
// left out (its statistics hold the wall time the image took).
std::map<std::string, std::string> filesOf(const std::string& folder) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    const std::string rel = fs::relative(e.path(), folder).string();
    if (!e.is_regular_file() || fs::path(rel).parent_path().empty()) continue;
    const bool timed = rel.size() > 11 && rel.compare(rel.size() - 11, 11, "_scene.json") == 0;
    out[rel] = timed ? "" : readFile(e.path().string());
  }
  return out;
}

// The names whose contents differ (or that only one has): short failure messages.
std::string differences(const std::map<std::string, std::string>& a,
                        const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [name, text] : a)
    if (!b.count(name) || b.at(name) != text) out += name + " ";
  for (const auto& [name, text] : b)
    if (!a.count(name)) out += name + " ";
  return out;
}

TEST(DatasetMerge, TwoShardsMergedAreTheWholeSetAndAMissingShardIsRefused) {
  TempDir dir;
  makeTinySet(dir / "whole", kRoot, 4, {2});
  makeTinySet(dir / "a", kRoot, 4, {2}, 1, 2);
  makeTinySet(dir / "b", kRoot, 4, {2}, 2, 2);
  EXPECT_EQ(filesOf(dir / "a").size() + filesOf(dir / "b").size(), filesOf(dir / "whole").size());
  EXPECT_THAT(errorOf([&] { mergeDatasets({dir / "a"}, dir / "m"); }),
              HasSubstr("1 of 2 images are missing"));
  EXPECT_FALSE(fs::exists(dir / "m"));
  EXPECT_THAT(errorOf([&] {
                mergeDatasets({dir / "a", dir / "a"}, dir / "m");
              }),
              HasSubstr("is in two shards"));
  const MergeSummary s = mergeDatasets({dir / "a", dir / "b"}, dir / "merged");
  EXPECT_EQ(s.images, 2);
  EXPECT_EQ(s.objects, 2);
  EXPECT_EQ(differences(filesOf(dir / "merged"), filesOf(dir / "whole")), "");
  // One generation.json, as the unsharded run wrote it.
  EXPECT_EQ(readFile(dir / "merged/generation.json"), readFile(dir / "whole/generation.json"));
}

TEST(DatasetMerge, AShardResumesOnlyAsItselfAndRefusesAnotherSetsShards) {
  TempDir dir;
  makeTinySet(dir / "a", kRoot, 4, {2}, 1, 2);
  EXPECT_THAT(errorOf([&] { makeTinySet(dir / "a", kRoot, 4, {2}, 2, 2); }),
              HasSubstr("this dataset was made with shard"));
  makeTinySet(dir / "other", kRoot, 5, {2}, 2, 2);
  EXPECT_THAT(errorOf([&] {
                mergeDatasets({dir / "a", dir / "other"}, dir / "m");
              }),
              HasSubstr("was made with other options"));
}

}  // namespace
}  // namespace orangesim::dataset
