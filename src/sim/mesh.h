// sim: triangle meshes read from OBJ and STL files (the formats URDFs point at), in metres, in
// the file's own frame; scaled by the URDF's <mesh scale>. No rendering state here.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace orangesim::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      // metres
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise
};

// .obj (v / f lines; polygons fan-triangulated; "o"/"g" groups split into parts) or .stl
// (binary or ASCII). Throws Error naming file (and line for OBJ) on bad input or an empty mesh.
TriangleMesh loadMesh(const std::string& path);

// The parts of an OBJ file, one per "o" or "g" group (a mesh without groups is one part):
// several convex parts of one link, as concave objects are modelled.
std::vector<TriangleMesh> loadMeshParts(const std::string& path);

// A closed box of `size` (m) centred on the origin, triangles facing outwards.
TriangleMesh boxMesh(const Eigen::Vector3d& size);

// Mass properties of a closed triangle mesh of uniform density (signed tetrahedra from the
// origin): volume (m^3), centre of mass (m) and inertia tensor about it for `mass` kg. Throws
// Error when the volume is not positive (an open or inside-out mesh).
struct MassProperties {
  double volume = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};
MassProperties massProperties(const TriangleMesh& mesh, double mass);

// Writes an OBJ with one "o" group per part (used by the scripts that make the project's meshes
// and by tests).
void writeObj(const std::string& path, const std::vector<TriangleMesh>& parts);

}  // namespace orangesim::sim
