// sim: objects whose folder points at a real YCB mesh directory. objects/<id>/ycb.yaml holding
// `mesh_dir: /path/to/ycb/<id>` replaces the generated shape of objects/<id>/<id>.urdf with the
// scanned mesh, keeping that URDF's mass and friction; inertia comes from the mesh.
#pragma once

#include <string>

#include "sim/urdf_loader.h"

namespace orangesim::sim {

// The URDF at `urdf_path`, or, when a ycb.yaml lies beside it, the same object with the YCB
// mesh (google_16k/, tsdf/ or poisson/textured.obj, or textured.obj, in mesh_dir) as its visual
// and collision shape (the convex hull of each OBJ group). Throws Error naming the file at fault.
UrdfFile loadObjectUrdf(const std::string& urdf_path);
// The URDF text loadObjectUrdf reads: the file's, or the one made for the YCB mesh.
std::string objectUrdfText(const std::string& urdf_path);

}  // namespace orangesim::sim
