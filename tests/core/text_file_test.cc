// Whole files as text and the FNV-1a digest: the published test vectors, and a clear error for a
// file that is not there.
#include "core/text_file.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace orangesim {
namespace {

TEST(TextFile, ReadsEveryByteAndNamesAMissingFile) {
  const auto path = std::filesystem::temp_directory_path() / "orangesim_text_file_test.bin";
  const std::string bytes("a\0b\r\nc", 6);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(readTextFile(path.string()), bytes);
  std::filesystem::remove(path);
  try {
    readTextFile(path.string(), "URDF");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": cannot open URDF"), std::string::npos)
        << e.what();
  }
}

TEST(TextFile, DigestIsFnv1aOf64Bits) {
  // The FNV authors' test vectors for FNV-1a 64.
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(digestHex("foobar"), "85944171f73967e8");
}

}  // namespace
}  // namespace orangesim
