// Files written atomically: the contents arrive whole under the final name, no temporary is left
// behind, and a folder that does not exist is an error naming the file.
#include "core/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  testing::TempDir dir;
  writeFileAtomically(dir / "a.txt", "first\n");
  writeFileAtomically(dir / "a.txt", "second\n");
  EXPECT_EQ(read(dir / "a.txt"), "second\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
}

TEST(AtomicFile, MovesIntoPlaceOverAnOldFile) {
  testing::TempDir dir;
  testing::writeFile(dir / "new", "new");
  testing::writeFile(dir / "old", "old");
  moveIntoPlace(dir / "new", dir / "old");
  EXPECT_EQ(read(dir / "old"), "new");
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingTheFile) {
  testing::TempDir dir;
  EXPECT_THAT(testing::errorOf([&] { writeFileAtomically(dir / "no/such/a.txt", "x"); }),
              ::testing::HasSubstr("no/such/a.txt"));
}

}  // namespace
}  // namespace orangesim
