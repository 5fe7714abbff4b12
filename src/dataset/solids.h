// dataset: convex solids as closed triangle meshes, the building blocks of the procedural
// objects (object_family.h). Bullet's moving bodies collide as convex hulls, so a concave object
// is a set of these, each one convex (or, for thin sectors of curved walls, convex to within
// float rounding), all in metres.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/mesh.h"

namespace orangesim::dataset {

// The solid between two polygons of the same vertex count (each planar, vertex i of one joined
// to vertex i of the other): two fan-triangulated caps and a quad per side. Faces point outwards
// whatever the polygons' winding. A box, a frustum, a wall sector and a tube segment are lofts.
sim::TriangleMesh loft(const std::vector<Eigen::Vector3d>& bottom,
                       const std::vector<Eigen::Vector3d>& top);

// A regular `segments`-gon of `radius` in the plane through `center` spanned by unit vectors u
// and v (vertex k at angle 2 pi k / segments from u towards v).
std::vector<Eigen::Vector3d> circle(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                    const Eigen::Vector3d& v, double radius, int segments);

// An axis-aligned box of full extents `size` centred on `center`.
sim::TriangleMesh boxSolid(const Eigen::Vector3d& size, const Eigen::Vector3d& center);

// The frustum about the z axis between heights z0 < z1 with radii r0 and r1 (a cylinder when
// equal), as a `segments`-gon loft.
sim::TriangleMesh frustum(double z0, double r0, double z1, double r1, int segments);

// The ellipsoid of semi-axes (a, b, c) centred on the origin: `rings` latitude bands of
// `segments` quads (triangles at the poles).
sim::TriangleMesh ellipsoid(const Eigen::Vector3d& semi_axes, int rings, int segments);

// Total volume of closed meshes (m^3), and the meshes moved by `offset`.
double volume(const std::vector<sim::TriangleMesh>& parts);
void translate(std::vector<sim::TriangleMesh>& parts, const Eigen::Vector3d& offset);
// The axis-aligned bounds of the parts' vertices.
void bounds(const std::vector<sim::TriangleMesh>& parts, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

}  // namespace orangesim::dataset
