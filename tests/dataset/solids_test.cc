// Convex solids: lofts are closed and their faces point outwards.
#include "dataset/solids.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "testutil/error_of.h"

namespace orangesim::dataset {
namespace {

TEST(Solids, LoftsAreClosedAndPointOutwards) {
  // A unit box given clockwise and counter-clockwise has volume 1 either way.
  std::vector<Eigen::Vector3d> ccw{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Eigen::Vector3d> cw(ccw.rbegin(), ccw.rend());
  auto lifted = [](std::vector<Eigen::Vector3d> p) {
    for (auto& v : p) v.z() += 1;
    return p;
  };
  EXPECT_NEAR(volume({loft(ccw, lifted(ccw))}), 1.0, 1e-12);
  EXPECT_NEAR(volume({loft(cw, lifted(cw))}), 1.0, 1e-12);
  EXPECT_NEAR(volume({frustum(0, 1, 2, 1, 256)}), 2 * 3.14159265, 1e-3);
  EXPECT_NEAR(volume({ellipsoid(Eigen::Vector3d(1, 2, 3), 64, 128)}), 4.0 / 3 * 3.14159265 * 6,
              0.05);
  EXPECT_THAT(testing::errorOf([&] {
                loft(ccw, {{0, 0, 1}});
              }),
              ::testing::HasSubstr("same vertex count"));
}

}  // namespace
}  // namespace orangesim::dataset
