#include "sim/ycb_object.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/mesh.h"
#include "sim/world.h"
#include "testutil/error_of.h"
#include "testutil/temp_dir.h"

namespace orangesim::sim {
namespace {

using orangesim::testing::errorOf;
using orangesim::testing::TempDir;
using orangesim::testing::writeFile;

TEST(YcbObject, UsesTheScannedMeshWithTheModelsMassAndFriction) {
  TempDir dir;
  writeFile(dir / "objects/brick/brick.urdf",
            "<robot name='brick'><link name='brick'><inertial><mass value='0.2'/><inertia "
            "ixx='1e-4' ixy='0' ixz='0' "
            "iyy='1e-4' iyz='0' izz='1e-4'/></inertial><collision><geometry><box size='0.01 0.01 "
            "0.01'/></geometry>"
            "</collision><contact><lateral_friction value='0.7'/></contact></link></robot>");
  std::filesystem::create_directories(dir.path() / "scans/brick/google_16k");
  writeObj(dir / "scans/brick/google_16k/textured.obj",
           {boxMesh({0.05, 0.08, 0.06})});  // centred, as scans often are
  writeFile(dir / "objects/brick/ycb.yaml", "mesh_dir: ../../scans/brick\n");

  const UrdfFile u = loadObjectUrdf(dir / "objects/brick/brick.urdf");
  EXPECT_DOUBLE_EQ(u.model->getRoot()->inertial->mass, 0.2);
  EXPECT_NEAR(u.model->getRoot()->inertial->ixx, 0.2 * (0.08 * 0.08 + 0.06 * 0.06) / 12, 1e-9);
  EXPECT_DOUBLE_EQ(u.contacts.at("brick").lateral, 0.7);

  // It rests on a table with its lowest point on the top, 6 cm tall.
  World world;
  world.addStaticBox("table", {1, 1, 0.1}, poseAt(0, 0, -0.05));
  Body& b = world.addBody(u, poseAt(0, 0, 0.001), false, "brick");
  world.stepFor(1.0);
  EXPECT_NEAR(b.worldBounds().min().z(), 0.0, 0.003);
  EXPECT_NEAR(b.worldBounds().max().z(), 0.06, 0.003);
}

TEST(YcbObject, MissingMeshSaysWhereItLooked) {
  TempDir dir;
  writeFile(dir / "o/o.urdf",
            "<robot name='o'><link name='o'><inertial><mass value='0.2'/><inertia ixx='1e-4' "
            "ixy='0' ixz='0' iyy='1e-4' "
            "iyz='0' izz='1e-4'/></inertial></link></robot>");
  writeFile(dir / "o/ycb.yaml", "mesh_dir: /nonexistent/ycb/o\n");
  EXPECT_THAT(errorOf([&] { loadObjectUrdf(dir / "o/o.urdf"); }),
              ::testing::HasSubstr(
                  "no YCB mesh found (looked for /nonexistent/ycb/o/google_16k/textured.obj"));
}

TEST(YcbObject, WithoutYcbYamlItIsThePlainUrdf) {
  const UrdfFile u = loadObjectUrdf(std::string(ORANGESIM_SOURCE_DIR) +
                                    "/objects/001_chips_can/001_chips_can.urdf");
  EXPECT_EQ(u.model->getRoot()->collision_array[0]->geometry->type, urdf::Geometry::CYLINDER);
}

}  // namespace
}  // namespace orangesim::sim
