// render: what a URDF looks like, as triangles: each link's visual shapes (boxes, cylinders and
// spheres tessellated, meshes loaded and scaled) with their colours and poses in the link frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose.h"
#include "sim/mesh.h"
#include "sim/urdf_loader.h"

namespace orangesim::render {

struct VisualPart {
  std::string link;
  Pose link_from_part = Pose::Identity();
  sim::TriangleMesh mesh;  // m, in the part's frame, triangles facing outwards
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};  // the URDF material's colour, else grey
};

// Every visual of every link. Throws orangesim::Error naming the URDF and the link for a mesh
// that cannot be read.
std::vector<VisualPart> visualParts(const sim::UrdfFile& urdf);

// Closed meshes of the primitive shapes, centred on the origin (the cylinder along z).
sim::TriangleMesh cylinderMesh(double radius, double length, int segments = 32);
sim::TriangleMesh sphereMesh(double radius, int rings = 16, int segments = 32);

}  // namespace orangesim::render
