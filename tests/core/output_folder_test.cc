// A command's output folder: made when missing, a used one refused naming the flag, emptied when
// overwriting (nothing of the earlier output left), and a file in its place refused.
#include "core/output_folder.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(OutputFolder, AUsedFolderIsRefusedOrEmptied) {
  testing::TempDir dir;
  const std::string out = dir / "out";
  prepareOutputFolder(out, ExistingOutput::kRefuse);
  EXPECT_FALSE(fs::exists(out));  // made for the check only: the writer makes it
  fs::create_directories(out);
  prepareOutputFolder(out, ExistingOutput::kRefuse);  // empty: as good as new
  EXPECT_TRUE(fs::is_empty(out));                     // the write probe is gone
  fs::create_directories(out + "/old");
  std::ofstream(out + "/old/a.txt") << "earlier";
  std::ofstream(out + "/b.txt") << "earlier";
  EXPECT_THAT(testing::errorOf([&] { prepareOutputFolder(out, ExistingOutput::kRefuse); }),
              HasSubstr(out + ": holds 2 entries already; pass --overwrite"));
  EXPECT_TRUE(fs::exists(out + "/b.txt"));  // a refusal loses nothing
  prepareOutputFolder(out, ExistingOutput::kOverwrite);
  EXPECT_TRUE(fs::is_empty(out));
  fs::create_directories(out + "/.git");
  EXPECT_THAT(testing::errorOf([&] { prepareOutputFolder(out, ExistingOutput::kOverwrite); }),
              HasSubstr("will not empty it"));
  EXPECT_TRUE(fs::exists(out + "/.git"));
  std::ofstream(dir / "file") << "x";
  EXPECT_THAT(
      testing::errorOf([&] { prepareOutputFolder(dir / "file", ExistingOutput::kOverwrite); }),
      HasSubstr("is a file, not a folder"));
}

}  // namespace
}  // namespace orangesim
