// The machine's FP32 peak, measured: each thread runs twelve independent chains of fused
// multiply-adds on registers (AVX-512 where the CPU has it, else AVX2), nothing from memory. This
// is the compute bound the network benchmarks report their ratios against (issue 5).
#pragma once

#include <immintrin.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

namespace orangesim::bench {

// Twelve chains: enough to cover the FMA latency (4 cycles) on two FMA pipes.
#define ORANGESIM_FMA_CHAINS(VEC, SET1, FMA, LANES)                                                \
  VEC a0 = SET1(1.0f), a1 = SET1(1.001f), a2 = SET1(1.002f), a3 = SET1(1.003f), a4 = SET1(1.004f), \
      a5 = SET1(1.005f), a6 = SET1(1.006f), a7 = SET1(1.007f), a8 = SET1(1.008f),                  \
      a9 = SET1(1.009f), a10 = SET1(1.01f), a11 = SET1(1.011f);                                    \
  const VEC b = SET1(0.999999f), c = SET1(1e-7f);                                                  \
  for (long k = 0; k < n; ++k) {                                                                   \
    a0 = FMA(a0, b, c), a1 = FMA(a1, b, c), a2 = FMA(a2, b, c), a3 = FMA(a3, b, c);                \
    a4 = FMA(a4, b, c), a5 = FMA(a5, b, c), a6 = FMA(a6, b, c), a7 = FMA(a7, b, c);                \
    a8 = FMA(a8, b, c), a9 = FMA(a9, b, c), a10 = FMA(a10, b, c), a11 = FMA(a11, b, c);            \
  }                                                                                                \
  const VEC sum = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9 + a10 + a11;                     \
  float lanes[LANES];                                                                              \
  std::memcpy(lanes, &sum, sizeof lanes);                                                          \
  return lanes[0];

__attribute__((target("avx512f"))) inline float fmaChains512(long n) {
  ORANGESIM_FMA_CHAINS(__m512, _mm512_set1_ps, _mm512_fmadd_ps, 16)
}
__attribute__((target("avx2,fma"))) inline float fmaChains256(long n) {
  ORANGESIM_FMA_CHAINS(__m256, _mm256_set1_ps, _mm256_fmadd_ps, 8)
}
#undef ORANGESIM_FMA_CHAINS

struct Peak {
  double flops_per_second = 0;
  const char* isa = "";
};

// FP32 FLOP/s of `threads` threads, each running the chains for about a quarter of a second.
inline Peak measureFp32Peak(int threads) {
  const bool avx512 = __builtin_cpu_supports("avx512f");
  const int lanes = avx512 ? 16 : 8;
  const long n = 25'000'000;
  std::vector<float> sink(threads);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] { sink[t] = avx512 ? fmaChains512(n) : fmaChains256(n); });
  for (auto& t : pool) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {2.0 * lanes * 12 * double(n) * threads / seconds, avx512 ? "AVX-512" : "AVX2"};
}

}  // namespace orangesim::bench
