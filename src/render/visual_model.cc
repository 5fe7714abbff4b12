#include "render/visual_model.h"

#include "core/units.h"

#include <cmath>

#include "core/error.h"

namespace orangesim::render {

namespace {

Pose toPose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Pose out = Pose::Identity();
  out.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  out.rotate(Eigen::Quaterniond(w, x, y, z).normalized());
  return out;
}

sim::TriangleMesh shapeMesh(const sim::UrdfFile& urdf, const urdf::Link& link,
                            const urdf::Geometry& g) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return sim::boxMesh(Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return cylinderMesh(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE:
      return sphereMesh(static_cast<const urdf::Sphere&>(g).radius);
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const auto it = urdf.mesh_paths.find(m.filename);
      if (it == urdf.mesh_paths.end())
        throw Error(urdf.path + ": link '" + link.name + "': visual mesh '" + m.filename +
                    "' was not resolved");
      sim::TriangleMesh mesh;
      try {
        mesh = sim::loadMesh(it->second);
      } catch (const Error& e) {
        throw Error(urdf.path + ": link '" + link.name + "': " + e.what());
      }
      for (auto& v : mesh.vertices)
        v = v.cwiseProduct(Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
      return mesh;
    }
  }
  throw Error(urdf.path + ": link '" + link.name + "': unknown visual geometry");
}

}  // namespace

std::vector<VisualPart> visualParts(const sim::UrdfFile& urdf) {
  std::vector<VisualPart> parts;
  std::vector<urdf::LinkSharedPtr> links;
  urdf.model->getLinks(links);
  for (const auto& link : links) {
    for (const auto& visual : link->visual_array) {
      if (!visual || !visual->geometry) continue;
      VisualPart part;
      part.link = link->name;
      part.link_from_part = toPose(visual->origin);
      part.mesh = shapeMesh(urdf, *link, *visual->geometry);
      if (visual->material) {
        const urdf::Color& c = visual->material->color;
        part.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
      }
      parts.push_back(std::move(part));
    }
  }
  return parts;
}

sim::TriangleMesh cylinderMesh(double radius, double length, int segments) {
  sim::TriangleMesh m;
  const double h = length / 2;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = int(m.vertices.size()), top = bottom + 1;
  m.vertices.emplace_back(0, 0, -h);
  m.vertices.emplace_back(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({top, t0, t1});
  }
  return m;
}

sim::TriangleMesh sphereMesh(double radius, int rings, int segments) {
  sim::TriangleMesh m;
  m.vertices.emplace_back(0, 0, -radius);  // south pole
  for (int r = 1; r < rings; ++r) {
    const double polar = kPi * r / rings;  // from the south pole
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * s / segments;
      m.vertices.emplace_back(radius * std::sin(polar) * std::cos(a),
                              radius * std::sin(polar) * std::sin(a), -radius * std::cos(polar));
    }
  }
  const int north = int(m.vertices.size());
  m.vertices.emplace_back(0, 0, radius);
  auto at = [&](int ring, int s) { return 1 + (ring - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, at(1, s + 1), at(1, s)});
    m.triangles.push_back({north, at(rings - 1, s), at(rings - 1, s + 1)});
    for (int r = 1; r < rings - 1; ++r) {
      m.triangles.push_back({at(r, s), at(r, s + 1), at(r + 1, s + 1)});
      m.triangles.push_back({at(r, s), at(r + 1, s + 1), at(r + 1, s)});
    }
  }
  return m;
}

}  // namespace orangesim::render
