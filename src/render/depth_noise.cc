#include "render/depth_noise.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/rng.h"

namespace orangesim::render {

void DepthNoise::check() const {
  auto finite_non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
  if (!(baseline > 0) || !std::isfinite(baseline))
    throw Error("depth noise: baseline must be positive, not " + std::to_string(baseline));
  if (!finite_non_negative(disparity_sigma) || !finite_non_negative(disparity_step) ||
      !finite_non_negative(edge_jump) || edge_width < 0)
    throw Error("depth noise: sigma, step, edge jump and edge width must be non-negative");
  if (!(dropout >= 0 && dropout <= 1)) throw Error("depth noise: dropout must be in [0, 1]");
}

std::vector<float> noisyDepth(const std::vector<float>& perfect, const CameraIntrinsics& k,
                              const DepthNoise& noise, std::uint64_t seed) {
  noise.check();
  const int w = k.width, h = k.height;
  if (perfect.size() != std::size_t(w) * std::size_t(h))
    throw Error("depth noise: the image has " + std::to_string(perfect.size()) +
                " pixels, the camera " + std::to_string(w) + "x" + std::to_string(h));
  auto at = [&](int c, int r) { return perfect[std::size_t(r) * std::size_t(w) + std::size_t(c)]; };

  // Holes: the far side of every depth jump (the part of the scene the projector cannot light).
  std::vector<char> hole(perfect.size(), 0);
  if (noise.edge_width > 0) {
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const float z = at(c, r);
        for (const auto& [dc, dr] : {std::pair{1, 0}, std::pair{0, 1}}) {
          if (c + dc >= w || r + dr >= h) continue;
          const float n = at(c + dc, r + dr);
          const bool jump = (z == 0) != (n == 0) || std::abs(z - n) > noise.edge_jump;
          if (!jump || (z == 0 && n == 0)) continue;
          // Mark edge_width pixels on the far side (nothing counts as farthest).
          const bool far_is_next = z != 0 && (n == 0 || n > z);
          for (int i = 0; i < noise.edge_width; ++i) {
            const int fc = far_is_next ? c + dc * (1 + i) : c - dc * i;
            const int fr = far_is_next ? r + dr * (1 + i) : r - dr * i;
            if (fc >= 0 && fc < w && fr >= 0 && fr < h)
              hole[std::size_t(fr) * std::size_t(w) + std::size_t(fc)] = 1;
          }
        }
      }
    }
  }

  Rng rng = streamRng(seed, 0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double fb = k.fx * noise.baseline;
  std::vector<float> out(perfect.size(), 0.0f);
  for (std::size_t i = 0; i < perfect.size(); ++i) {
    // Draw for every pixel, valid or not, so a pixel's noise does not depend on the others.
    const double g = gauss(rng), u = unit(rng);
    const double z = perfect[i];
    if (z <= 0 || hole[i] || u < noise.dropout) continue;
    double d = fb / z + noise.disparity_sigma * g;
    if (noise.disparity_step > 0) d = std::round(d / noise.disparity_step) * noise.disparity_step;
    if (d <= 0) continue;
    const double reading = fb / d;
    if (reading >= k.near && reading <= k.far) out[i] = float(reading);
  }
  return out;
}

DepthPair jacquardDepthPair(const std::vector<float>& perfect, const CameraIntrinsics& k,
                            const DepthNoise& noise, std::uint64_t seed) {
  return {perfect, noisyDepth(perfect, k, noise, seed)};
}

}  // namespace orangesim::render
