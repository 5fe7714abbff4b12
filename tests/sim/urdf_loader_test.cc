#include "sim/urdf_loader.h"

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

// A base and one revolute link; MASS and MESH are substituted per test.
std::string twoLinks(const std::string& mass, const std::string& geometry) {
  return R"(<robot name="r">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm">
    <inertial><mass value=")" +
         mass + R"("/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry>)" +
         geometry + R"(</geometry></collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
</robot>)";
}

TEST(UrdfLoader, ReadsAValidRobotAndResolvesMeshes) {
  TempDir dir;
  writeFile(dir / "meshes/arm.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  writeFile(dir / "r.urdf", twoLinks("0.5", R"(<mesh filename="package://r/meshes/arm.obj"/>)"));
  const UrdfFile u = loadUrdf(dir / "r.urdf");
  ASSERT_TRUE(u.model);
  EXPECT_EQ(u.model->getName(), "r");
  EXPECT_EQ(u.model->getRoot()->name, "base");
  EXPECT_EQ(u.model->getJoint("shoulder")->type, urdf::Joint::REVOLUTE);
  EXPECT_EQ(u.mesh_paths.at("package://r/meshes/arm.obj"), dir / "meshes/arm.obj");
}

TEST(UrdfLoader, MissingMeshNamesLinkAndFile) {
  TempDir dir;
  writeFile(dir / "r.urdf", twoLinks("0.5", R"(<mesh filename="meshes/gone.stl"/>)"));
  const std::string e = errorOf([&] { loadUrdf(dir / "r.urdf"); });
  EXPECT_THAT(e, HasSubstr("r.urdf: link 'arm': mesh 'meshes/gone.stl' not found"));
}

TEST(UrdfLoader, ZeroMassOnAMovingLinkIsAnError) {
  const std::string e =
      errorOf([&] { parseUrdf(twoLinks("0", "<box size=\"0.1 0.1 0.1\"/>"), "x.urdf"); });
  EXPECT_THAT(e, HasSubstr("x.urdf: link 'arm' moves (joint 'shoulder') but has no positive mass"));
}

TEST(UrdfLoader, JointWithMissingParentGivesUrdfdomsReason) {
  std::string xml = twoLinks("0.5", "<box size=\"0.1 0.1 0.1\"/>");
  xml.replace(xml.find("<parent link=\"base\"/>"), 21, "<parent link=\"nowhere\"/>");
  const std::string e = errorOf([&] { parseUrdf(xml, "bad.urdf"); });
  EXPECT_THAT(e, HasSubstr("bad.urdf: not a valid URDF"));
  EXPECT_THAT(e, HasSubstr("nowhere"));
}

TEST(UrdfLoader, MalformedXmlAndMissingFile) {
  EXPECT_THAT(errorOf([&] { parseUrdf("<robot name='r'><link", "broken.urdf"); }),
              HasSubstr("broken.urdf:1: not valid XML"));
  // The line of the element left open.
  EXPECT_THAT(errorOf([&] { parseUrdf("<robot name='r'>\n<link>\n</robot>", "b.urdf"); }),
              HasSubstr("b.urdf:2: not valid XML (XML_ERROR_MISMATCHED_ELEMENT)"));
  EXPECT_THAT(errorOf([&] { loadUrdf("/nonexistent/robot.urdf"); }), HasSubstr("cannot open URDF"));
}

}  // namespace
}  // namespace orangesim::sim
