// What a URDF looks like: primitives tessellated into closed meshes of the right size, each
// visual with its link, pose and colour, and a mesh that cannot be read named with its link.
#include "render/visual_model.h"

#include <cmath>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::render {
namespace {

double farthest(const sim::TriangleMesh& m) {
  double r = 0;
  for (const auto& v : m.vertices) r = std::max(r, v.norm());
  return r;
}

TEST(VisualModel, PrimitivesAreClosedMeshesOfTheirSize) {
  const sim::TriangleMesh sphere = sphereMesh(0.05, 8, 16);
  EXPECT_NEAR(farthest(sphere), 0.05, 1e-9);
  const sim::TriangleMesh cylinder = cylinderMesh(0.02, 0.1, 12);
  double top = -1, bottom = 1, radius = 0;
  for (const auto& v : cylinder.vertices) {
    top = std::max(top, v.z());
    bottom = std::min(bottom, v.z());
    radius = std::max(radius, v.head<2>().norm());
  }
  EXPECT_NEAR(top, 0.05, 1e-9);
  EXPECT_NEAR(bottom, -0.05, 1e-9);
  EXPECT_NEAR(radius, 0.02, 1e-9);
  // Closed: every edge is shared by exactly two triangles.
  for (const sim::TriangleMesh* m : {&sphere, &cylinder}) {
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m->triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    for (const auto& [edge, n] : edges) EXPECT_EQ(n, 2);
  }
}

TEST(VisualModel, EachVisualKeepsItsLinkPoseAndColour) {
  const sim::UrdfFile urdf = sim::parseUrdf(
      "<robot name='r'><link name='a'><visual><origin xyz='0 0 0.1'/><geometry><box size='0.1 "
      "0.2 0.3'/></geometry><material name='red'><color rgba='1 0 0 1'/></material></visual>"
      "<visual><geometry><sphere radius='0.02'/></geometry></visual></link></robot>",
      "/virtual/r.urdf");
  const std::vector<VisualPart> parts = visualParts(urdf);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].link, "a");
  EXPECT_NEAR(parts[0].link_from_part.translation().z(), 0.1, 1e-9);
  EXPECT_EQ(parts[0].rgba, Eigen::Vector4f(1, 0, 0, 1));
  EXPECT_EQ(parts[1].rgba, Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f));  // grey without a material
  EXPECT_NEAR(farthest(parts[1].mesh), 0.02, 1e-9);
}

TEST(VisualModel, AnUnreadableMeshIsAnErrorNamingTheLink) {
  testing::TempDir dir;
  testing::writeFile(dir / "broken.obj", "v 0 0 0\nf 1 2 9\n");
  const sim::UrdfFile urdf = sim::parseUrdf(
      "<robot name='r'><link name='shell'><visual><geometry><mesh filename='broken.obj'/>"
      "</geometry></visual></link></robot>",
      dir / "r.urdf");
  EXPECT_THAT(testing::errorOf([&] { visualParts(urdf); }),
              ::testing::AllOf(::testing::HasSubstr("shell"), ::testing::HasSubstr("broken.obj")));
}

}  // namespace
}  // namespace orangesim::render
