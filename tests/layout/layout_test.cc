// The layout rules of src/ (docs/ARCHITECTURE.md "Layout rules"): scripts/check_layout.py holds
// the tree to them, and finds each kind of breach in a tree made to break it.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testutil/command.h"
#include "testutil/temp_dir.h"

namespace {

using ::testing::HasSubstr;

using Result = orangesim::testing::CommandResult;

Result checkLayout(const std::string& root, const std::string& only) {
  const std::string cmd = "python3 " + std::string(ORANGESIM_SOURCE_DIR) +
                          "/scripts/check_layout.py --root " + root + " --only " + only + " 2>&1";
  return orangesim::testing::runCommand(cmd);
}

TEST(Layout, SourceFollowsTheRules) {
  const Result r = checkLayout(ORANGESIM_SOURCE_DIR, "files,functions,includes,tests");
  EXPECT_EQ(r.status, 0) << r.out;
}

// A tree that breaks every rule once: a long file, a long function, a header cycle and a header
// without a test.
TEST(Layout, EachBreachIsFound) {
  orangesim::testing::TempDir dir;
  std::string long_function = "void f() {\n";
  for (int i = 0; i < 61; ++i) long_function += "  g();\n";
  long_function += "}\n";
  std::string long_file;
  for (int i = 0; i < 401; ++i) long_file += "// line\n";
  orangesim::testing::writeFile(dir / "src/a/long.cc", long_function);
  orangesim::testing::writeFile(dir / "src/a/big.cc", long_file);
  orangesim::testing::writeFile(dir / "src/a/x.h", "#pragma once\n#include \"b/y.h\"\n");
  orangesim::testing::writeFile(dir / "src/b/y.h", "#pragma once\n#include \"a/x.h\"\n");
  const Result r = checkLayout(dir.path().string(), "files,functions,includes,tests");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("src/a/big.cc: 401 lines"));
  EXPECT_THAT(r.out, HasSubstr("function f is 63 lines"));
  EXPECT_THAT(r.out, HasSubstr("include cycle between headers: a/x.h -> b/y.h -> a/x.h"));
  EXPECT_THAT(r.out, HasSubstr("include cycle between libraries: a -> b -> a"));
  EXPECT_THAT(r.out, HasSubstr("src/a/x.h: no test file tests/a/x_test.cc"));
}

}  // namespace
