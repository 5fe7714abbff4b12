// orange: the arithmetic a network runs in. bf16 runs the convolutions on the CPU's bf16 dot
// products (AVX512-BF16 where the CPU has them, emulated by oneDNN where it does not) with bf16
// weights and activations; the maps out, the loss and the weights a trainer keeps stay float.
// docs/RESULTS.md has its speed and what it changes in accuracy.
#pragma once

#include <string>

namespace orangesim::orange {

enum class Precision { kFloat32, kBFloat16 };
Precision parsePrecision(const std::string& name);  // "fp32", "bf16"; throws Error otherwise
std::string toString(Precision precision);

}  // namespace orangesim::orange
