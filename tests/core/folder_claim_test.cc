// A results folder's manifest: written by the first run, equal identities pass, the first key
// that differs is named with both values, and a file that is not a manifest is refused.
#include "core/folder_claim.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

TEST(FolderClaim, TheFirstRunWritesItAndAnotherIsRefusedByKey) {
  testing::TempDir dir;
  const std::string path = dir / "run.json";
  const json mine = {{"experiment", "a"}, {"seed", 1}, {"note", "not compared"}};
  claimFolder(path, mine, {"experiment", "seed"}, "run");
  ASSERT_TRUE(std::filesystem::exists(path));
  json same = mine;
  same["note"] = "other";
  EXPECT_NO_THROW(claimFolder(path, same, {"experiment", "seed"}, "run"));
  json other = mine;
  other["seed"] = 2;
  EXPECT_THAT(testing::errorOf([&] {
                claimFolder(path, other, {"experiment", "seed"}, "run");
              }),
              HasSubstr(path + ": made by another run: seed is 1 there, 2 here"));
  std::ofstream(path) << "[1, 2";
  EXPECT_THAT(testing::errorOf([&] { claimFolder(path, mine, {"seed"}, "run"); }),
              HasSubstr("not a run manifest"));
}

}  // namespace
}  // namespace orangesim
