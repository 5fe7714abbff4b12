#include "dataset/solids.h"

#include <cmath>

#include "core/error.h"
#include "core/units.h"

namespace orangesim::dataset {
namespace {

double signedVolume(const sim::TriangleMesh& m) {
  double six_v = 0;
  for (const auto& t : m.triangles)
    six_v += m.vertices[std::size_t(t[0])].dot(
        m.vertices[std::size_t(t[1])].cross(m.vertices[std::size_t(t[2])]));
  return six_v / 6.0;
}

// Turns every face inside out when the mesh as built encloses a negative volume.
void orientOutwards(sim::TriangleMesh& m) {
  if (signedVolume(m) >= 0) return;
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace

sim::TriangleMesh loft(const std::vector<Eigen::Vector3d>& bottom,
                       const std::vector<Eigen::Vector3d>& top) {
  if (bottom.size() != top.size() || bottom.size() < 3)
    throw Error("loft: needs two polygons of the same vertex count, at least 3");
  const int n = int(bottom.size());
  sim::TriangleMesh m;
  m.vertices = bottom;
  m.vertices.insert(m.vertices.end(), top.begin(), top.end());
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i + 1, i});          // bottom cap
    m.triangles.push_back({n, n + i, n + i + 1});  // top cap
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  orientOutwards(m);
  return m;
}

std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                    const Eigen::Vector3d& v, double radius, int segments) {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    points.push_back(center + radius * (std::cos(a) * u + std::sin(a) * v));
  }
  return points;
}

sim::TriangleMesh boxSolid(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
  const Eigen::Vector3d h = size / 2;
  auto rect = [&](double z) {
    return std::vector<Eigen::Vector3d>{
        center + Eigen::Vector3d(-h.x(), -h.y(), z), center + Eigen::Vector3d(h.x(), -h.y(), z),
        center + Eigen::Vector3d(h.x(), h.y(), z), center + Eigen::Vector3d(-h.x(), h.y(), z)};
  };
  return loft(rect(-h.z()), rect(h.z()));
}

sim::TriangleMesh frustum(double z0, double r0, double z1, double r1, int segments) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  return loft(circle(Eigen::Vector3d(0, 0, z0), x, y, r0, segments),
              circle(Eigen::Vector3d(0, 0, z1), x, y, r1, segments));
}

sim::TriangleMesh ellipsoid(const Eigen::Vector3d& s, int rings, int segments) {
  if (rings < 2 || segments < 3) throw Error("ellipsoid: needs at least 2 rings and 3 segments");
  sim::TriangleMesh m;
  m.vertices.push_back(Eigen::Vector3d(0, 0, -s.z()));  // south pole
  for (int r = 1; r < rings; ++r) {
    const double lat = -kPi / 2 + kPi * r / rings;
    for (int k = 0; k < segments; ++k) {
      const double lon = 2 * kPi * k / segments;
      m.vertices.push_back(Eigen::Vector3d(s.x() * std::cos(lat) * std::cos(lon),
                                           s.y() * std::cos(lat) * std::sin(lon),
                                           s.z() * std::sin(lat)));
    }
  }
  m.vertices.push_back(Eigen::Vector3d(0, 0, s.z()));  // north pole
  const int north = int(m.vertices.size()) - 1;
  auto at = [&](int ring, int k) { return 1 + (ring - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    m.triangles.push_back({0, at(1, k + 1), at(1, k)});
    m.triangles.push_back({north, at(rings - 1, k), at(rings - 1, k + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.push_back({at(r, k), at(r, k + 1), at(r + 1, k + 1)});
      m.triangles.push_back({at(r, k), at(r + 1, k + 1), at(r + 1, k)});
    }
  }
  orientOutwards(m);
  return m;
}

double volume(const std::vector<sim::TriangleMesh>& parts) {
  double v = 0;
  for (const auto& p : parts) v += signedVolume(p);
  return v;
}

void translate(std::vector<sim::TriangleMesh>& parts, const Eigen::Vector3d& offset) {
  for (auto& p : parts)
    for (auto& v : p.vertices) v += offset;
}

void bounds(const std::vector<sim::TriangleMesh>& parts, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(1e300);
  hi = -lo;
  for (const auto& p : parts)
    for (const auto& v : p.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
}

}  // namespace orangesim::dataset
