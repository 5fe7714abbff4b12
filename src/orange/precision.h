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

// Whether this CPU has the AVX-512 that oneDNN's bf16 kernels need (native AVX512-BF16 or AMX, or
// AVX-512 BW/VL, on which oneDNN emulates bf16). On an AVX2-only CPU oneDNN builds no bf16
// convolution (the inference plan says so), and torch's bf16 autocast gradients were measured
// far from fp32's (docs/RESULTS.md, "The hand from above").
bool cpuRunsBf16();

// "avx512" or "avx2": the class of vector arithmetic torch, oneDNN and OpenBLAS dispatch to on
// this CPU, which rounds a network's floats its own way (records made on one class differ from
// the other's in their last bits).
std::string cpuVectorClass();

}  // namespace orangesim::orange
