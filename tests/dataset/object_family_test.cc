// Procedural objects: every family makes closed convex parts of a graspable size, the same draw
// gives the same files, and each object loads as a URDF and settles on a plane in Bullet.
#include "dataset/object_family.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dataset/solids.h"
#include "sim/scene.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::dataset {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ObjectFamilies, EveryFamilyIsGraspableAndNoLongerThanTheLimit) {
  const ObjectRanges ranges;
  for (ObjectFamily f : allObjectFamilies()) {
    Rng rng = streamRng(7, std::uint64_t(f));
    for (int i = 0; i < 20; ++i) {
      const ProceduralObject o = makeObject(f, i, rng, ranges);
      SCOPED_TRACE(o.name);
      ASSERT_FALSE(o.parts.empty());
      for (const auto& p : o.parts) EXPECT_GT(volume({p}), 0);
      Eigen::Vector3d lo, hi;
      bounds(o.parts, lo, hi);
      const Eigen::Vector3d extent = hi - lo;
      EXPECT_NEAR(lo.z(), 0, 1e-12);  // standing on its frame's origin
      EXPECT_NEAR(lo.x() + hi.x(), 0, 1e-12);
      EXPECT_LE(extent.minCoeff(), ranges.max_stroke);
      EXPECT_LE(extent.maxCoeff(), ranges.max_length + 1e-9);
      EXPECT_GE(o.mass, 0.01);
      EXPECT_LE(o.mass, ranges.max_mass);
      EXPECT_GE(o.friction, ranges.friction_min);
      EXPECT_LE(o.friction, ranges.friction_max);
    }
  }
}

TEST(ObjectFamilies, TheSameDrawWritesTheSameFiles) {
  testing::TempDir dir;
  for (const char* sub : {"a", "b"}) {
    Rng rng = streamRng(3, 0);
    writeObject(makeObject(ObjectFamily::kMug, 4, rng), dir / sub);
  }
  EXPECT_EQ(contents(dir / "a/00004_mug.urdf"), contents(dir / "b/00004_mug.urdf"));
  EXPECT_EQ(contents(dir / "a/00004_mug.obj"), contents(dir / "b/00004_mug.obj"));
}

// Each family's URDF loads and, dropped onto a plane, comes to rest without a blow-up.
TEST(ObjectFamilies, EachLoadsAndSettlesOnAPlane) {
  testing::TempDir dir;
  for (ObjectFamily f : allObjectFamilies()) {
    Rng rng = streamRng(11, std::uint64_t(f));
    const ProceduralObject o = makeObject(f, 0, rng);
    SCOPED_TRACE(o.name);
    sim::SceneDescription scene;
    scene.boxes.push_back(
        sim::sceneBox("plane", {2, 2, 0.1}, Pose(Eigen::Translation3d(0, 0, -0.05))));
    sim::SceneBody body;
    body.name = "object";
    body.urdf = writeObject(o, dir / "objects");
    body.pose = Pose(Eigen::Translation3d(0, 0, 0.05)) *
                Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized());
    scene.bodies.push_back(body);
    const auto world = sim::SceneModel(scene).build();
    ASSERT_NO_THROW(world->stepFor(2.0));
    const sim::Body& b = world->body("object");
    EXPECT_LT(b.baseLinearVelocity().norm(), 0.05);
    // On the plane, not through it: the lowest vertex (Bullet's bounds are loose boxes).
    double lowest = 1e9;
    for (const auto& part : o.parts)
      for (const auto& v : part.vertices) lowest = std::min(lowest, (b.linkPose(-1) * v).z());
    EXPECT_GT(lowest, -0.003);
    EXPECT_LT(lowest, 0.003);
  }
}

// Objects are drawn from the families in turn; sorted by name (how the object-wise split orders
// them) they keep that order, so the last tenth, the test set, holds every family.
TEST(ObjectFamilies, SortedNamesInterleaveTheFamilies) {
  const std::vector<ObjectFamily> families = allObjectFamilies();
  std::vector<std::pair<std::string, ObjectFamily>> objects;
  for (int i = 0; i < 10 * int(families.size()); ++i)
    objects.emplace_back(objectName(families[std::size_t(i) % families.size()], i),
                         families[std::size_t(i) % families.size()]);
  std::sort(objects.begin(), objects.end());
  std::set<ObjectFamily> in_test;
  for (std::size_t i = objects.size() - families.size(); i < objects.size(); ++i)
    in_test.insert(objects[i].second);
  EXPECT_EQ(in_test.size(), families.size());
  EXPECT_EQ(objectName(ObjectFamily::kTBar, 42), "00042_t_bar");
}

TEST(ObjectFamilies, NamesParseAndMistakesAreNamed) {
  EXPECT_EQ(parseObjectFamilies("all").size(), allObjectFamilies().size());
  EXPECT_EQ(parseObjectFamilies("box,torus"),
            (std::vector<ObjectFamily>{ObjectFamily::kBox, ObjectFamily::kTorus}));
  for (ObjectFamily f : allObjectFamilies()) EXPECT_EQ(parseObjectFamily(toString(f)), f);
  EXPECT_THAT(testing::errorOf([] { parseObjectFamilies("box,cube"); }),
              ::testing::HasSubstr("unknown object family 'cube' (families: box, cylinder"));
}

}  // namespace
}  // namespace orangesim::dataset
