// The structured-light sensor model on synthetic depth images.
#include "render/depth_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.h"

namespace orangesim::render {
namespace {

std::vector<float> flat(double z) { return std::vector<float>(640 * 480, float(z)); }

TEST(DepthNoise, ErrorGrowsAsDisparityNoiseSays) {
  const CameraIntrinsics k = astraIntrinsics();
  DepthNoise noise;
  noise.disparity_step = 0;  // noise alone
  for (double z : {1.0, 2.0}) {
    const std::vector<float> d = noisyDepth(flat(z), k, noise, 1);
    double sum = 0, sum2 = 0;
    for (float v : d) sum += v, sum2 += double(v) * v;
    const double mean = sum / double(d.size());
    const double sigma = std::sqrt(sum2 / double(d.size()) - mean * mean);
    const double expected = z * z * noise.disparity_sigma / (k.fx * noise.baseline);
    EXPECT_NEAR(mean, z, 5e-4 * z * z);
    EXPECT_NEAR(sigma, expected, 0.05 * expected) << "at " << z << " m";
  }
}

TEST(DepthNoise, DisparitiesComeInSteps) {
  const CameraIntrinsics k = astraIntrinsics();
  DepthNoise noise;
  const std::vector<float> d = noisyDepth(flat(1.5), k, noise, 2);
  std::set<float> values(d.begin(), d.end());
  EXPECT_LT(values.size(), 20u);  // a handful of quantised readings
  for (float v : values) {
    const double disparity = k.fx * noise.baseline / v;
    EXPECT_NEAR(disparity / noise.disparity_step, std::round(disparity / noise.disparity_step),
                1e-3);
  }
}

TEST(DepthNoise, HolesOnTheFarSideOfADepthJump) {
  const CameraIntrinsics k = astraIntrinsics();
  std::vector<float> step(640 * 480);
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) step[std::size_t(r * 640 + c)] = c < 320 ? 1.0f : 2.0f;
  DepthNoise noise;
  noise.edge_width = 2;
  const std::vector<float> d = noisyDepth(step, k, noise, 3);
  for (int r = 0; r < 480; r += 37) {
    EXPECT_GT(d[std::size_t(r * 640 + 319)], 0) << r;  // the near side stays
    EXPECT_EQ(d[std::size_t(r * 640 + 320)], 0) << r;  // two pixels of shadow
    EXPECT_EQ(d[std::size_t(r * 640 + 321)], 0) << r;
    EXPECT_GT(d[std::size_t(r * 640 + 322)], 0) << r;
  }
}

TEST(DepthNoise, SeededAndNothingStaysNothing) {
  const CameraIntrinsics k = astraIntrinsics();
  DepthNoise noise;
  std::vector<float> scene = flat(1.2);
  for (int i = 0; i < 1000; ++i) scene[std::size_t(i)] = 0;
  const auto a = noisyDepth(scene, k, noise, 7);
  EXPECT_EQ(a, noisyDepth(scene, k, noise, 7));
  EXPECT_NE(a, noisyDepth(scene, k, noise, 8));
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a[std::size_t(i)], 0.0f);
  noise.dropout = 1;
  for (float v : noisyDepth(scene, k, noise, 7)) ASSERT_EQ(v, 0.0f);
  const DepthPair pair = jacquardDepthPair(scene, k, DepthNoise{}, 7);
  EXPECT_EQ(pair.perfect, scene);
  EXPECT_EQ(pair.stereo, a);
}

TEST(DepthNoise, BadInputIsAnError) {
  const CameraIntrinsics k = astraIntrinsics();
  EXPECT_THROW(noisyDepth(std::vector<float>(10, 1.0f), k, DepthNoise{}, 1), Error);
  DepthNoise bad;
  bad.disparity_sigma = -1;
  EXPECT_THROW(noisyDepth(flat(1), k, bad, 1), Error);
  bad = DepthNoise{};
  bad.dropout = 2;
  EXPECT_THROW(noisyDepth(flat(1), k, bad, 1), Error);
}

}  // namespace
}  // namespace orangesim::render
