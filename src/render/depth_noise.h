// render: a structured-light depth sensor's errors, applied to a perfect rendered depth image:
// disparity noise and quantisation (so the error grows with the square of the distance), holes
// where the depth jumps (the projector's shadow at object edges) and random dropouts. Off unless
// asked for; seeded, so the same seed gives the same noisy image.
#pragma once

#include <cstdint>
#include <vector>

#include "render/camera.h"

namespace orangesim::render {

struct DepthNoise {
  // Disparity d = fx * baseline / z (pixels). Astra-like numbers.
  double baseline = 0.075;        // m between projector and sensor
  double disparity_sigma = 0.07;  // px, Gaussian: about 1.8 mm at 1 m, 7 mm at 2 m
  double disparity_step = 0.125;  // px: disparities come in 1/8 px steps; 0 = continuous
  double edge_jump = 0.02;        // m: neighbours this far apart in depth make a hole...
  int edge_width = 1;             // ...this many pixels wide on the far side; 0 = no holes
  double dropout = 0.0;           // probability that any valid pixel reads nothing

  // Throws orangesim::Error for negative or non-finite numbers, or a baseline that is not positive.
  void check() const;
};

// The sensor's reading of `perfect` (row-major metres, 0 = nothing, as Frame::depth) through
// `intrinsics`, drawing from a stream seeded with `seed`. Pixels that end up outside the clip
// range read 0.
std::vector<float> noisyDepth(const std::vector<float>& perfect, const CameraIntrinsics& intrinsics,
                              const DepthNoise& noise, std::uint64_t seed);

// Jacquard's two depth images of one scene: the renderer's perfect depth and the sensor's.
struct DepthPair {
  std::vector<float> perfect, stereo;
};
DepthPair jacquardDepthPair(const std::vector<float>& perfect, const CameraIntrinsics& intrinsics,
                            const DepthNoise& noise, std::uint64_t seed);

}  // namespace orangesim::render
