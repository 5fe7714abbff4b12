#include "core/rng.h"

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(StreamRng, SameSeedAndIndexGiveSameNumbers) {
  Rng a = streamRng(7, 3), b = streamRng(7, 3);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a(), b());
}

TEST(StreamRng, DifferentIndicesDiffer) {
  Rng a = streamRng(7, 3), b = streamRng(7, 4), c = streamRng(8, 3);
  const auto x = a();
  EXPECT_NE(x, b());
  EXPECT_NE(x, c());
}

}  // namespace
}  // namespace orangesim
