#include "orange/network.h"

#include <cmath>

#include "core/error.h"

namespace orangesim::orange {

void NetworkSpec::check() const {
  if (heads == Heads::kOrange && bins < 1)
    throw Error("network: ORANGE heads need at least 1 orientation bin, not " +
                std::to_string(bins));
  if (backbone == Backbone::kUNet && unet_width < 1)
    throw Error("network: the U-Net width must be at least 1, not " + std::to_string(unet_width));
}

int NetworkSpec::outputChannels() const { return heads == Heads::kOrange ? 5 * bins + 1 : 4; }

double NetworkSpec::forwardMultiplyAdds(int size) const {
  const double pixels = double(size) * size;  // at full resolution; level l has pixels / 4^l
  auto conv = [](double at, int in, int out, int kernel) {
    return at * in * out * kernel * kernel;
  };
  const int features = backbone == Backbone::kGgCnn2 ? 16 : unet_width;
  double macs = conv(pixels, features, outputChannels(), 1);  // the 1x1 heads
  if (backbone == Backbone::kGgCnn2) {
    return macs + conv(pixels, 1, 16, 11) + conv(pixels, 16, 16, 5) +
           2 * conv(pixels / 4, 16, 16, 5) + conv(pixels / 16, 16, 32, 5) +
           conv(pixels / 16, 32, 32, 5) + conv(pixels / 16, 32, 16, 3) +  // transposed, on 80²
           conv(pixels / 4, 16, 16, 3);                                   // transposed, on 160²
  }
  const int w = unet_width;
  const int widths[5] = {w, 2 * w, 4 * w, 8 * w, 8 * w};
  auto double_conv = [&](double at, int in, int out) {
    return conv(at, in, out, 3) + conv(at, out, out, 3);
  };
  int in = 1;
  for (int level = 0; level < 5; ++level) {
    macs += double_conv(pixels / std::pow(4.0, level), in, widths[level]);
    in = widths[level];
  }
  const int outs[4] = {4 * w, 2 * w, w, w};
  for (int i = 0; i < 4; ++i) {
    const double below = pixels / std::pow(4.0, 4 - i), here = pixels / std::pow(4.0, 3 - i);
    macs += conv(below, in, in, 2) + double_conv(here, in + widths[3 - i], outs[i]);
    in = outs[i];
  }
  return macs;
}

std::string toString(Backbone b) { return b == Backbone::kGgCnn2 ? "ggcnn2" : "unet"; }
std::string toString(Heads h) { return h == Heads::kOrange ? "orange" : "ggcnn"; }

Backbone parseBackbone(const std::string& name) {
  if (name == "ggcnn2") return Backbone::kGgCnn2;
  if (name == "unet") return Backbone::kUNet;
  throw Error("unknown backbone '" + name + "' (use ggcnn2 or unet)");
}

Heads parseHeads(const std::string& name) {
  if (name == "orange") return Heads::kOrange;
  if (name == "ggcnn") return Heads::kGgCnn;
  throw Error("unknown maps '" + name + "' (use orange or ggcnn)");
}

}  // namespace orangesim::orange
