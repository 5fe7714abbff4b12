#include "sim/ycb_object.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "core/config.h"
#include "core/error.h"
#include "core/text_file.h"
#include "sim/mesh.h"

namespace orangesim::sim {
namespace fs = std::filesystem;

std::string objectUrdfText(const std::string& urdf_path) {
  const fs::path folder = fs::path(urdf_path).parent_path();
  const fs::path spec = folder / "ycb.yaml";
  if (!fs::exists(spec)) return readTextFile(urdf_path, "URDF");

  const Config c = Config::load(spec.string());
  c.allowOnly({"mesh_dir"});
  fs::path dir = c.text("mesh_dir");
  if (dir.is_relative()) dir = folder / dir;
  std::string mesh;
  std::string tried;
  for (const char* candidate :
       {"google_16k/textured.obj", "tsdf/textured.obj", "poisson/textured.obj", "textured.obj"}) {
    const fs::path p = dir / candidate;
    tried += (tried.empty() ? "" : ", ") + p.string();
    if (fs::is_regular_file(p)) {
      mesh = fs::absolute(p).lexically_normal().string();
      break;
    }
  }
  if (mesh.empty())
    throw Error(c.where("mesh_dir") + ": no YCB mesh found (looked for " + tried + ")");

  // Mass and friction stay those of the project's model of the object.
  const UrdfFile base = loadUrdf(urdf_path);
  const auto root = base.model->getRoot();
  if (!root->inertial || !(root->inertial->mass > 0))
    throw fileError(urdf_path, 0, "the object has no mass");
  const double mass = root->inertial->mass;
  MassProperties p;
  double lowest = 0;
  try {
    const TriangleMesh m = loadMesh(mesh);
    p = massProperties(m, mass);
    lowest = m.vertices.front().z();
    for (const auto& v : m.vertices) lowest = std::min(lowest, v.z());
  } catch (const Error& e) {
    throw fileError(mesh, 0, e.what());
  }
  // The object's frame sits on the table at its lowest point, as the project's own models do.
  const double lift = -lowest;
  const Eigen::Matrix3d& i = p.inertia;
  std::string contact;
  if (const auto it = base.contacts.find(root->name); it != base.contacts.end()) {
    contact = fmt::format(
        "<contact><lateral_friction value='{}'/><rolling_friction value='{}'/><spinning_friction "
        "value='{}'/></contact>",
        std::max(0.0, it->second.lateral), std::max(0.0, it->second.rolling),
        std::max(0.0, it->second.spinning));
  }
  const std::string xml = fmt::format(
      "<robot name='{0}'><link name='{0}'><inertial><origin xyz='{1} {2} {3}'/><mass value='{4}'/>"
      "<inertia ixx='{5}' ixy='{6}' ixz='{7}' iyy='{8}' iyz='{9}' izz='{10}'/></inertial>"
      "<visual><origin xyz='0 0 {13}'/><geometry><mesh filename='{11}'/></geometry></visual>"
      "<collision><origin xyz='0 0 {13}'/><geometry><mesh "
      "filename='{11}'/></geometry></collision>{12}</link></robot>",
      root->name, p.center.x(), p.center.y(), p.center.z() + lift, mass, i(0, 0), i(0, 1), i(0, 2),
      i(1, 1), i(1, 2), i(2, 2), mesh, contact, lift);
  return xml;
}

UrdfFile loadObjectUrdf(const std::string& urdf_path) {
  return parseUrdf(objectUrdfText(urdf_path), urdf_path);
}

}  // namespace orangesim::sim
