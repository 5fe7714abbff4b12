#include "sim/mesh.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim::sim {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// OBJ face index "7", "7/1", "7//3" or negative (relative) -> 0-based vertex index.
int objIndex(const std::string& token, int vertex_count, const std::string& path, int line) {
  const std::string first = token.substr(0, token.find('/'));
  char* end = nullptr;
  const long v = std::strtol(first.c_str(), &end, 10);
  if (first.empty() || *end != '\0' || v == 0)
    throw fileError(path, line, "bad face index '" + token + "'");
  const long index = v > 0 ? v - 1 : vertex_count + v;
  if (index < 0 || index >= vertex_count) {
    throw fileError(path, line, "face index " + std::to_string(v) + " refers to a missing vertex");
  }
  return static_cast<int>(index);
}

std::vector<TriangleMesh> readObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open mesh");
  std::vector<Eigen::Vector3d> all;  // OBJ indices are global across groups
  std::vector<std::vector<std::array<int, 3>>> groups(1);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Eigen::Vector3d v;
      if (!(s >> v.x() >> v.y() >> v.z()) || !v.allFinite()) throw fileError(path, n, "bad vertex");
      all.push_back(v);
    } else if (tag == "f") {
      std::vector<int> idx;
      for (std::string t; s >> t;)
        idx.push_back(objIndex(t, static_cast<int>(all.size()), path, n));
      if (idx.size() < 3) throw fileError(path, n, "a face needs at least 3 vertices");
      for (std::size_t k = 1; k + 1 < idx.size(); ++k)
        groups.back().push_back({idx[0], idx[k], idx[k + 1]});
    } else if ((tag == "o" || tag == "g") && !groups.back().empty()) {
      groups.emplace_back();
    }
  }
  std::vector<TriangleMesh> parts;
  for (const auto& tris : groups) {
    if (tris.empty()) continue;
    // Each part keeps only the vertices it uses, so a convex hull of a part is that part's.
    TriangleMesh m;
    std::vector<int> remap(all.size(), -1);
    for (const auto& t : tris) {
      std::array<int, 3> local{};
      for (int k = 0; k < 3; ++k) {
        int& r = remap[static_cast<std::size_t>(t[k])];
        if (r < 0) {
          r = static_cast<int>(m.vertices.size());
          m.vertices.push_back(all[static_cast<std::size_t>(t[k])]);
        }
        local[k] = r;
      }
      m.triangles.push_back(local);
    }
    parts.push_back(std::move(m));
  }
  if (parts.empty()) throw fileError(path, 0, "mesh has no faces");
  return parts;
}

TriangleMesh readStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open mesh");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TriangleMesh m;
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const int i = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, c});
    m.triangles.push_back({i, i + 1, i + 2});
  };
  std::uint32_t count = 0;
  if (data.size() >= 84) std::memcpy(&count, data.data() + 80, 4);
  if (data.size() >= 84 && data.size() == 84 + 50ull * count) {  // binary
    for (std::uint32_t t = 0; t < count; ++t) {
      float f[9];
      std::memcpy(f, data.data() + 84 + 50ull * t + 12, sizeof f);
      add({f[0], f[1], f[2]}, {f[3], f[4], f[5]}, {f[6], f[7], f[8]});
    }
  } else {  // ASCII: "vertex x y z" lines, three per facet
    std::istringstream s(data);
    std::vector<Eigen::Vector3d> facet;
    std::string word;
    while (s >> word) {
      if (word != "vertex") continue;
      Eigen::Vector3d v;
      if (!(s >> v.x() >> v.y() >> v.z())) throw fileError(path, 0, "bad ASCII STL vertex");
      facet.push_back(v);
      if (facet.size() == 3) {
        add(facet[0], facet[1], facet[2]);
        facet.clear();
      }
    }
  }
  if (m.triangles.empty()) throw fileError(path, 0, "mesh has no triangles (not an STL file?)");
  for (const auto& v : m.vertices) {
    if (!v.allFinite()) throw fileError(path, 0, "mesh has a non-finite vertex");
  }
  return m;
}

}  // namespace

std::vector<TriangleMesh> loadMeshParts(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "obj") return readObj(path);
  if (ext == "stl") return {readStl(path)};
  throw fileError(path, 0, "unsupported mesh format '." + ext + "' (use .obj or .stl)");
}

TriangleMesh loadMesh(const std::string& path) {
  TriangleMesh all;
  for (const TriangleMesh& part : loadMeshParts(path)) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (const auto& t : part.triangles)
      all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return all;
}

TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.push_back(0.5 * Eigen::Vector3d((i & 1) ? size.x() : -size.x(),
                                               (i & 2) ? size.y() : -size.y(),
                                               (i & 4) ? size.z() : -size.z()));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

MassProperties massProperties(const TriangleMesh& mesh, double mass) {
  // Each triangle and the origin span a tetrahedron; its signed volume and second moments
  // (canonical tetrahedron integrals) add up to the solid's.
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of r r^T dV
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    const Eigen::Vector3d sum = a + b + c;
    second += v / 20.0 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (!(volume > 0)) throw Error("mesh encloses no positive volume (open or inside out)");
  MassProperties p;
  p.volume = volume;
  p.center = first / volume;
  const double density = mass / volume;
  // About the centre of mass: subtract the parallel-axis part, then I = tr(S) 1 - S.
  const Eigen::Matrix3d s = density * (second - volume * p.center * p.center.transpose());
  p.inertia = s.trace() * Eigen::Matrix3d::Identity() - s;
  return p;
}

void writeObj(const std::string& path, const std::vector<TriangleMesh>& parts) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw fileError(path, 0, "cannot write mesh");
  int offset = 1;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    out << "o part" << p << "\n";
    for (const auto& v : parts[p].vertices)
      out << fmt::format("v {:.6f} {:.6f} {:.6f}\n", v.x(), v.y(), v.z());
    for (const auto& t : parts[p].triangles) {
      out << "f " << t[0] + offset << " " << t[1] + offset << " " << t[2] + offset << "\n";
    }
    offset += static_cast<int>(parts[p].vertices.size());
  }
  if (!out.flush()) throw fileError(path, 0, "failed writing mesh");
}

}  // namespace orangesim::sim
