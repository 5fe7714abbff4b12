// orange: which network ORANGE runs, in plain terms (no libtorch here, so that other libraries
// can name a model without compiling torch): the backbone, the heads and their sizes.
#pragma once

#include <string>

namespace orangesim::orange {

enum class Backbone {
  kGgCnn2,  // GG-CNN2: 66,676 parameters with its plain heads
  kUNet,    // U-Net, 4 levels, base width a parameter (the paper's 64: 14.8 M parameters)
};

enum class Heads {
  kOrange,  // per bin: Q, cos 2phi, sin 2phi, W and O; one graspability map
  kGgCnn,   // the GG-CNN baseline: one Q, cos, sin and W
};

struct NetworkSpec {
  Backbone backbone = Backbone::kGgCnn2;
  Heads heads = Heads::kOrange;
  int bins = 3;         // N orientation bins (ORANGE heads only)
  int unet_width = 16;  // the U-Net's first level channels; later levels 2x, 4x, 8x, 8x

  // Throws orangesim::Error for fewer than 1 bin or a U-Net width below 1.
  void check() const;
  // Output channels of the heads: 5N + 1 (ORANGE) or 4 (GG-CNN).
  int outputChannels() const;
  // Multiply-adds of one forward pass on a size x size image: every convolution, transposed ones at
  // their own count (each input pixel times the kernel), batch norm, ReLU and pooling left out.
  // Twice this is the FLOP count the benchmarks hold the measured time against.
  double forwardMultiplyAdds(int size) const;
};

std::string toString(Backbone b);                 // "ggcnn2", "unet"
std::string toString(Heads h);                    // "orange", "ggcnn"
Backbone parseBackbone(const std::string& name);  // throws Error naming the choices
Heads parseHeads(const std::string& name);

}  // namespace orangesim::orange
