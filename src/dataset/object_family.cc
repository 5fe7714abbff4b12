#include "dataset/object_family.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"
#include "dataset/solids.h"

namespace orangesim::dataset {
namespace {

constexpr int kRound = 16;  // segments of round cross-sections (each vertex costs in collisions)

struct FamilyName {
  ObjectFamily family;
  const char* name;
};
const FamilyName kFamilies[] = {
    {ObjectFamily::kBox, "box"},       {ObjectFamily::kCylinder, "cylinder"},
    {ObjectFamily::kSphere, "sphere"}, {ObjectFamily::kEllipsoid, "ellipsoid"},
    {ObjectFamily::kPear, "pear"},     {ObjectFamily::kBottle, "bottle"},
    {ObjectFamily::kVase, "vase"},     {ObjectFamily::kMug, "mug"},
    {ObjectFamily::kBowl, "bowl"},     {ObjectFamily::kLBar, "l_bar"},
    {ObjectFamily::kTBar, "t_bar"},    {ObjectFamily::kTorus, "torus"},
};

using Parts = std::vector<sim::TriangleMesh>;

// A solid of revolution about z through the profile points (height, radius), bottom to top: one
// frustum per pair of neighbouring points, so each part is convex whatever the profile's shape.
Parts revolve(const std::vector<Eigen::Vector2d>& profile) {
  Parts parts;
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    parts.push_back(
        frustum(profile[i].x(), profile[i].y(), profile[i + 1].x(), profile[i + 1].y(), kRound));
  return parts;
}

// A profile sampled smoothly (cosine easing) through control points (t in [0, 1], r / R).
std::vector<Eigen::Vector2d> smoothProfile(const std::vector<Eigen::Vector2d>& control,
                                           double height, double radius, int levels) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i <= levels; ++i) {
    const double t = double(i) / levels;
    std::size_t k = 0;
    while (k + 2 < control.size() && control[k + 1].x() < t) ++k;
    const double span = control[k + 1].x() - control[k].x();
    const double s = std::clamp((t - control[k].x()) / span, 0.0, 1.0);
    const double w = 0.5 - 0.5 * std::cos(kPi * s);
    out.emplace_back(t * height, radius * ((1 - w) * control[k].y() + w * control[k + 1].y()));
  }
  return out;
}

// The wall between radii r_in < r_out from angle a0 to a1, between heights z0 and z1 (a sector
// of a tube: four corners at each height, so each face is planar and the sector convex).
sim::TriangleMesh wallSector(double r_in, double r_out, double a0, double a1, double z0,
                             double z1) {
  auto corners = [&](double z) {
    auto at = [&](double r, double a) {
      return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z);
    };
    return std::vector<Eigen::Vector3d>{at(r_in, a0), at(r_out, a0), at(r_out, a1), at(r_in, a1)};
  };
  return loft(corners(z0), corners(z1));
}

// A sloped band of a bowl's wall: the sector between levels (z0, inner r0, outer r0 + t) and
// (z1, r1, r1 + t), four coplanar corners at each level.
sim::TriangleMesh bandSector(double z0, double r0, double z1, double r1, double t, double a0,
                             double a1) {
  auto corners = [&](double z, double r) {
    auto at = [&](double rr, double a) {
      return Eigen::Vector3d(rr * std::cos(a), rr * std::sin(a), z);
    };
    return std::vector<Eigen::Vector3d>{at(r, a0), at(r + t, a0), at(r + t, a1), at(r, a1)};
  };
  return loft(corners(z0, r0), corners(z1, r1));
}

// Segments of a tube of radius `tube` bent along the circle of radius `major` about
// `center` in the plane spanned by unit u, v, from angle a0 to a1 (a torus when a full turn).
Parts bentTube(const Eigen::Vector3d& center, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
               double major, double tube, double a0, double a1, int segments) {
  const Eigen::Vector3d normal = u.cross(v);
  Parts parts;
  auto section = [&](double a) {
    const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
    return circle(center + major * radial, radial, normal, tube, 12);
  };
  for (int k = 0; k < segments; ++k) {
    const double b0 = a0 + (a1 - a0) * k / segments, b1 = a0 + (a1 - a0) * (k + 1) / segments;
    parts.push_back(loft(section(b0), section(b1)));
  }
  return parts;
}

// Draws uniformly within [lo, max(lo, hi)] from the object's stream.
struct Draw {
  Rng& rng;
  double operator()(double lo, double hi) const { return uniform(rng, lo, std::max(lo, hi)); }
};

Parts makeMug(const Draw& u) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  const double outer = u(0.03, 0.045), wall = u(0.006, 0.01), h = u(0.06, 0.12);
  const double floor = 0.006;
  Parts parts;
  const int sectors = 16;
  // The floor is one disc under the wall, so that standing, the mug touches the plane with
  // one part (a few contact points) instead of every wall sector.
  for (int k = 0; k < sectors; ++k)
    parts.push_back(wallSector(outer - wall, outer, 2 * kPi * k / sectors,
                               2 * kPi * (k + 1) / sectors, floor, h));
  parts.push_back(frustum(0, outer, floor, outer, kRound));
  // The handle: half a ring outside the wall on +x, its ends in the wall.
  const double ring = u(0.018, std::min(0.03, h / 2 - 0.012)), tube = u(0.004, 0.007);
  const Parts handle =
      bentTube(Eigen::Vector3d(outer - wall / 2, 0, h / 2), x, z, ring, tube, -kPi / 2, kPi / 2, 8);
  parts.insert(parts.end(), handle.begin(), handle.end());
  return parts;
}

Parts makeBowl(const Draw& u) {
  const double radius = u(0.05, 0.1), h = u(0.35, 0.55) * radius, wall = u(0.006, 0.01);
  Parts parts;
  const int bands = 4, sectors = 16;
  auto inner = [&](double t) {  // inner radius at height fraction t: a rounded cup
    return radius * (0.45 + 0.55 * std::sin(0.5 * kPi * t)) - wall;
  };
  // The wall stands on a base disc (the only part that touches the plane, as the mug's).
  for (int b = 0; b < bands; ++b) {
    const double t0 = double(b) / bands, t1 = double(b + 1) / bands;
    const double z0 = wall + t0 * (h - wall), z1 = wall + t1 * (h - wall);
    for (int k = 0; k < sectors; ++k)
      parts.push_back(bandSector(z0, inner(t0), z1, inner(t1), wall, 2 * kPi * k / sectors,
                                 2 * kPi * (k + 1) / sectors));
  }
  parts.push_back(frustum(0, inner(0) + wall, wall, inner(0) + wall, kRound));
  return parts;
}

// The L- and T-shaped bars: two boxes, the stem across the bar's end or its middle.
Parts makeBar(ObjectFamily family, const Draw& u, double grip, double longest) {
  const double w = u(0.02, std::min(0.05, grip)), t = u(0.015, 0.05);
  const double a = u(0.08, longest * 0.8), b = u(0.06, longest * 0.6);
  if (family == ObjectFamily::kLBar)
    return {boxSolid(Eigen::Vector3d(a, w, t), Eigen::Vector3d(a / 2, w / 2, 0)),
            boxSolid(Eigen::Vector3d(w, b, t), Eigen::Vector3d(w / 2, w + b / 2, 0))};
  return {boxSolid(Eigen::Vector3d(a, w, t), Eigen::Vector3d(0, w / 2, 0)),
          boxSolid(Eigen::Vector3d(w, b, t), Eigen::Vector3d(0, w + b / 2, 0))};
}

Parts makeParts(ObjectFamily family, Rng& rng, const ObjectRanges& r) {
  // The graspable cross-section leaves room for the candidates' 1 cm clearance on each side.
  const double grip = r.max_stroke - 0.025;
  const double longest = r.max_length;
  const Draw u{rng};
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  switch (family) {
    case ObjectFamily::kBox: {
      // Two sides within the stroke, so that whichever face it lands on, one side that shows
      // from above can be grasped.
      Eigen::Vector3d size(u(0.02, grip), u(0.02, grip), u(0.03, 0.85 * longest));
      std::shuffle(size.data(), size.data() + 3, rng);
      return {boxSolid(size, Eigen::Vector3d::Zero())};
    }
    case ObjectFamily::kCylinder: {
      const double radius = u(0.01, grip / 2), h = u(0.02, 0.8 * longest);
      return {frustum(0, radius, h, radius, kRound)};
    }
    case ObjectFamily::kSphere:
      return {ellipsoid(Eigen::Vector3d::Constant(u(0.015, grip / 2)), 8, kRound)};
    case ObjectFamily::kEllipsoid:
      return {ellipsoid(Eigen::Vector3d(u(0.015, grip / 2), u(0.02, 0.12), u(0.015, grip / 2)), 8,
                        kRound)};
    case ObjectFamily::kPear: {
      const double radius = u(0.02, grip / 2), h = u(2.2 * radius, 3.2 * radius);
      return revolve(
          smoothProfile({{0, 0.55}, {0.3, 1.0}, {0.7, 0.5}, {0.9, 0.4}, {1, 0.15}}, h, radius, 10));
    }
    case ObjectFamily::kBottle: {
      const double radius = u(0.015, grip / 2), h = u(0.1, longest * 0.9);
      const double neck = u(0.25, 0.45);
      return revolve(smoothProfile(
          {{0, 1.0}, {0.55, 1.0}, {0.75, neck}, {0.97, neck}, {1, neck * 1.15}}, h, radius, 10));
    }
    case ObjectFamily::kVase: {
      const double radius = u(0.02, grip / 2), h = u(0.08, 0.25);
      const double waist = u(0.45, 0.7);
      return revolve(
          smoothProfile({{0, 0.7}, {0.35, 1.0}, {0.75, waist}, {1, 0.85}}, h, radius, 10));
    }
    case ObjectFamily::kMug:
      return makeMug(u);
    case ObjectFamily::kBowl:
      return makeBowl(u);
    case ObjectFamily::kLBar:
    case ObjectFamily::kTBar:
      return makeBar(family, u, grip, longest);
    case ObjectFamily::kTorus: {
      const double tube = u(0.008, 0.02), major = u(0.03, 0.09);
      return bentTube(Eigen::Vector3d(0, 0, tube), x, y, major, tube, 0, 2 * kPi, 16);
    }
  }
  throw Error("makeObject: unknown family");
}

std::string number(double v) { return fmt::format("{:.9g}", v); }

}  // namespace

std::string toString(ObjectFamily family) {
  for (const auto& f : kFamilies)
    if (f.family == family) return f.name;
  return "?";
}

ObjectFamily parseObjectFamily(const std::string& name) {
  std::string known;
  for (const auto& f : kFamilies) {
    if (name == f.name) return f.family;
    known += (known.empty() ? "" : ", ") + std::string(f.name);
  }
  throw Error("unknown object family '" + name + "' (families: " + known + ")");
}

const std::vector<ObjectFamily>& allObjectFamilies() {
  static const std::vector<ObjectFamily> all = [] {
    std::vector<ObjectFamily> v;
    for (const auto& f : kFamilies) v.push_back(f.family);
    return v;
  }();
  return all;
}

std::vector<ObjectFamily> parseObjectFamilies(const std::string& list) {
  if (list == "all") return allObjectFamilies();
  std::vector<ObjectFamily> out;
  std::stringstream s(list);
  std::string item;
  while (std::getline(s, item, ','))
    if (!item.empty()) out.push_back(parseObjectFamily(item));
  if (out.empty()) throw Error("no object families in '" + list + "'");
  return out;
}

std::string objectName(ObjectFamily family, int index) {
  return fmt::format("{:05d}_{}", index, toString(family));
}

ProceduralObject makeObject(ObjectFamily family, int index, Rng& rng, const ObjectRanges& ranges) {
  ProceduralObject o;
  o.family = family;
  o.name = objectName(family, index);
  o.parts = makeParts(family, rng, ranges);
  Eigen::Vector3d lo, hi;
  bounds(o.parts, lo, hi);
  translate(o.parts, -Eigen::Vector3d((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, lo.z()));
  o.density = uniform(rng, ranges.density_min, ranges.density_max);
  o.mass = std::clamp(o.density * volume(o.parts), 0.01, ranges.max_mass);
  o.friction = uniform(rng, ranges.friction_min, ranges.friction_max);
  for (int i = 0; i < 3; ++i) o.color[i] = uniform(rng, 0.25, 0.95);
  return o;
}

std::string writeObject(const ProceduralObject& o, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the object folder: " + ec.message());
  sim::writeObj(dir + "/" + o.name + ".obj", o.parts);
  sim::TriangleMesh all;
  for (const auto& p : o.parts) {
    const int offset = int(all.vertices.size());
    all.vertices.insert(all.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (auto t : p.triangles)
      all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  const sim::MassProperties m = sim::massProperties(all, o.mass);
  const Eigen::Matrix3d& I = m.inertia;
  const std::string path = dir + "/" + o.name + ".urdf";
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<!-- made by orangesim dataset generate (dataset/object_family.h) -->\n"
      << "<robot name=\"" << o.name << "\">\n  <link name=\"" << o.name << "\">\n"
      << "    <inertial><origin xyz=\"" << number(m.center.x()) << " " << number(m.center.y())
      << " " << number(m.center.z()) << "\"/><mass value=\"" << number(o.mass)
      << "\"/><inertia ixx=\"" << number(I(0, 0)) << "\" ixy=\"" << number(I(0, 1)) << "\" ixz=\""
      << number(I(0, 2)) << "\" iyy=\"" << number(I(1, 1)) << "\" iyz=\"" << number(I(1, 2))
      << "\" izz=\"" << number(I(2, 2)) << "\"/></inertial>\n"
      << "    <visual><geometry><mesh filename=\"" << o.name << ".obj\"/></geometry>"
      << "<material name=\"" << o.name << "_color\"><color rgba=\"" << number(o.color.x()) << " "
      << number(o.color.y()) << " " << number(o.color.z()) << " 1\"/></material></visual>\n"
      << "    <collision><geometry><mesh filename=\"" << o.name
      << ".obj\"/></geometry></collision>\n"
      << "    <contact><lateral_friction value=\"" << number(o.friction)
      << "\"/><rolling_friction value=\"0.001\"/><spinning_friction value=\"0.001\"/></contact>\n"
      << "  </link>\n</robot>\n";
  writeFileAtomically(path, out.str());
  return path;
}

}  // namespace orangesim::dataset
