#include "orange/network.h"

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
