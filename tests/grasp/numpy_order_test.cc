// numpyArgsort against np.argsort itself: the orders of arrays full of ties, recorded with
// Debian 12's numpy 1.24.2 (np.argsort(keys), the default quicksort) as a hash and first entries.
#include "grasp/numpy_order.h"

#include <algorithm>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

namespace orangesim::grasp {
namespace {

// keys[i] = -((7919 i + (i^2 mod 13)) mod m): m distinct values, each repeated n/m times.
std::vector<float> tiedKeys(std::size_t n, std::uint64_t m) {
  std::vector<float> keys(n);
  for (std::uint64_t i = 0; i < n; ++i) keys[i] = -float((i * 7919 + (i * i) % 13) % m);
  return keys;
}

std::uint64_t orderHash(const std::vector<std::size_t>& order) {
  std::uint64_t h = 0;
  for (std::size_t x : order) h = (h * 1000003 + x) % (std::uint64_t(1) << 61);
  return h;
}

TEST(NumpyArgsort, TiesComeOutInNumpysOrder) {
  struct Recorded {
    std::size_t n;
    std::uint64_t m, hash;
    std::vector<std::size_t> first;
  };
  const Recorded recorded[] = {
      {17, 3, 1443380491671537302ull, {16, 14, 2, 13, 4, 11, 10, 12}},
      {40, 2, 2129422841251499774ull, {19, 37, 36, 33, 31, 30, 22, 21}},
      {1000, 5, 2235854008141742344ull, {329, 140, 269, 142, 268, 405, 145, 612}},
      {5000, 3, 307225186493999588ull, {1874, 4328, 2011, 2020, 2021, 2023, 4324, 2009}},
      {20000, 4, 401814533370274340ull, {5999, 6363, 15760, 15761, 6358, 6357, 15763, 6354}}};
  for (const Recorded& r : recorded) {
    const std::vector<std::size_t> order = numpyArgsort(tiedKeys(r.n, r.m));
    EXPECT_EQ(std::vector<std::size_t>(order.begin(), order.begin() + 8), r.first) << r.n;
    EXPECT_EQ(orderHash(order), r.hash) << r.n;
  }
}

// Whatever the ties, the keys come out sorted and every index once.
TEST(NumpyArgsort, SortsAscendingAndKeepsEveryIndex) {
  std::mt19937 rng(3);
  for (std::size_t n : {0u, 1u, 2u, 16u, 17u, 300u, 5000u}) {
    std::vector<float> keys(n);
    for (float& k : keys) k = float(rng() % 7);
    std::vector<std::size_t> order = numpyArgsort(keys);
    ASSERT_EQ(order.size(), n);
    for (std::size_t i = 1; i < n; ++i) EXPECT_LE(keys[order[i - 1]], keys[order[i]]);
    std::sort(order.begin(), order.end());
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(order[i], i);
  }
}

}  // namespace
}  // namespace orangesim::grasp
