#include "sim/mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::sim {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;
using ::testing::HasSubstr;

TEST(Mesh, ObjGroupsBecomePartsAndQuadsAreSplit) {
  TempDir dir;
  writeFile(dir / "m.obj",
            "# two parts\no a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\no b\nv 0 0 1\nv 1 0 "
            "1\nv 0 1 1\nf 5/1/1 6//2 -1\n");
  const auto parts = loadMeshParts(dir / "m.obj");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].triangles.size(), 2u);
  EXPECT_EQ(parts[0].vertices.size(), 4u);
  EXPECT_EQ(parts[1].vertices.size(), 3u);
  EXPECT_DOUBLE_EQ(parts[1].vertices[2].z(), 1.0);
  EXPECT_EQ(loadMesh(dir / "m.obj").triangles.size(), 3u);
}

TEST(Mesh, WriteObjRoundTrip) {
  TempDir dir;
  TriangleMesh a{{{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}}, {{0, 1, 2}}};
  TriangleMesh b{{{0, 0, 1}, {0.1, 0, 1}, {0, 0.1, 1}}, {{0, 2, 1}}};
  writeObj(dir / "w.obj", {a, b});
  const auto parts = loadMeshParts(dir / "w.obj");
  ASSERT_EQ(parts.size(), 2u);
  // Same triangle, same winding (vertices may be renumbered within a part).
  for (int k = 0; k < 3; ++k) {
    const auto& got =
        parts[1]
            .vertices[static_cast<std::size_t>(parts[1].triangles[0][static_cast<std::size_t>(k)])];
    const auto& want =
        b.vertices[static_cast<std::size_t>(b.triangles[0][static_cast<std::size_t>(k)])];
    EXPECT_NEAR((got - want).norm(), 0.0, 1e-6);
  }
}

TEST(Mesh, AsciiAndBinaryStl) {
  TempDir dir;
  writeFile(dir / "a.stl",
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
            "0\nendloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(loadMesh(dir / "a.stl").triangles.size(), 1u);
  std::string bin(80, '\0');
  const std::uint32_t n = 1;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  const float data[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 2, 0};
  bin.append(reinterpret_cast<const char*>(data), sizeof data);
  bin.append(2, '\0');
  writeFile(dir / "b.stl", bin);
  const TriangleMesh m = loadMesh(dir / "b.stl");
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_FLOAT_EQ(float(m.vertices[1].x()), 2.0f);
}

// A 0.1 x 0.2 x 0.3 m box of 1.2 kg: the box formulas.
TEST(Mesh, MassPropertiesOfABox) {
  const double x = 0.1, y = 0.2, z = 0.3;
  TriangleMesh m = boxMesh({x, y, z});
  for (auto& v : m.vertices) v += Eigen::Vector3d(x / 2, y / 2, z / 2);  // a corner at the origin
  const MassProperties p = massProperties(m, 1.2);
  EXPECT_NEAR(p.volume, x * y * z, 1e-12);
  EXPECT_NEAR((p.center - Eigen::Vector3d(x / 2, y / 2, z / 2)).norm(), 0, 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), 1.2 * (y * y + z * z) / 12, 1e-12);
  EXPECT_NEAR(p.inertia(1, 1), 1.2 * (x * x + z * z) / 12, 1e-12);
  EXPECT_NEAR(p.inertia(2, 2), 1.2 * (x * x + y * y) / 12, 1e-12);
  EXPECT_NEAR(p.inertia(0, 1), 0, 1e-12);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // inside out
  EXPECT_THAT(errorOf([&] { massProperties(m, 1.0); }), HasSubstr("no positive volume"));
}

TEST(Mesh, BadFilesNameFileAndLine) {
  TempDir dir;
  writeFile(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  EXPECT_THAT(errorOf([&] { loadMesh(dir / "bad.obj"); }), HasSubstr("bad.obj:3: face index 9"));
  writeFile(dir / "empty.obj", "v 0 0 0\n");
  EXPECT_THAT(errorOf([&] { loadMesh(dir / "empty.obj"); }), HasSubstr("no faces"));
  writeFile(dir / "x.ply", "ply\n");
  EXPECT_THAT(errorOf([&] { loadMesh(dir / "x.ply"); }), HasSubstr("unsupported mesh format"));
  EXPECT_THAT(errorOf([&] { loadMesh(dir / "gone.stl"); }), HasSubstr("cannot open"));
}

}  // namespace
}  // namespace orangesim::sim
