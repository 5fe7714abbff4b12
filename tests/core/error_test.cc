// The one exception: its message as given, and file errors in the compilers' FILE:LINE form.
#include "core/error.h"

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(Error, FileErrorsNameFileAndLineAsCompilersDo) {
  EXPECT_STREQ(fileError("a.yaml", 3, "bad key").what(), "a.yaml:3: bad key");
  EXPECT_STREQ(fileError("a.urdf", 0, "no robot").what(), "a.urdf: no robot");
  EXPECT_STREQ(Error("plain").what(), "plain");
  try {
    throw fileError("x", 1, "y");
  } catch (const std::runtime_error& e) {  // commands catch it as a runtime_error too
    EXPECT_STREQ(e.what(), "x:1: y");
  }
}

}  // namespace
}  // namespace orangesim
