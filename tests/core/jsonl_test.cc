#include "core/jsonl.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::readFile;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

TEST(JsonLines, DropsALastLineCutShortAndRewritesTheFileWithoutIt) {
  TempDir dir;
  writeFile(dir / "r.jsonl", "{\"a\": 1}\n\n{\"a\": 2}\n{\"a\": ");
  const auto records = readJsonLines(dir / "r.jsonl");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1]["a"], 2);
  EXPECT_EQ(readFile(dir / "r.jsonl"), "{\"a\": 1}\n{\"a\": 2}\n");
  EXPECT_TRUE(readJsonLines(dir / "none.jsonl").empty());
}

TEST(JsonLines, ABadLineBeforeTheLastIsAnErrorNamingIt) {
  TempDir dir;
  writeFile(dir / "r.jsonl", "{\"a\": 1}\nnot json\n{\"a\": 2}\n");
  EXPECT_THAT(errorOf([&] { readJsonLines(dir / "r.jsonl"); }),
              HasSubstr("r.jsonl:2: not a JSON record"));
}

}  // namespace
}  // namespace orangesim
