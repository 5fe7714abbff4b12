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

// A caller that knows the file adds it, once: a message that names it already stays as it is.
TEST(Error, AboutFileNamesThePathOnce) {
  EXPECT_STREQ(aboutFile("d.tiff", Error("no pixel has a depth")).what(),
               "d.tiff: no pixel has a depth");
  EXPECT_STREQ(aboutFile("d.tiff", fileError("d.tiff", 0, "cannot read")).what(),
               "d.tiff: cannot read");
}

}  // namespace
}  // namespace orangesim
