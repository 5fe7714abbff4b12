#include "orange/precision.h"

#include "core/error.h"

namespace orangesim::orange {

Precision parsePrecision(const std::string& name) {
  if (name == "fp32") return Precision::kFloat32;
  if (name == "bf16") return Precision::kBFloat16;
  throw Error("unknown precision '" + name + "' (use fp32 or bf16)");
}

std::string toString(Precision precision) {
  return precision == Precision::kBFloat16 ? "bf16" : "fp32";
}

bool cpuRunsBf16() {
  return __builtin_cpu_supports("avx512bf16") || __builtin_cpu_supports("amx-bf16") ||
         (__builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"));
}

std::string cpuVectorClass() { return __builtin_cpu_supports("avx512f") ? "avx512" : "avx2"; }

}  // namespace orangesim::orange
