// sim: reading a URDF file through urdfdom and checking what Bullet will need (meshes that exist,
// mass on every moving link); errors name the file and the link or joint at fault. Thread-safe.
#pragma once

#include <map>
#include <string>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include "core/pose.h"

namespace orangesim::sim {

// A parsed, checked URDF. `mesh_paths` maps each mesh filename as written in the URDF to the
// file it resolves to (relative to the URDF's folder; "file://" and "package://NAME/" prefixes
// are resolved against that folder too).
// Contact coefficients of one link from the URDF <contact> extension (as PyBullet reads it):
// <lateral_friction value=".."/>, <rolling_friction .../>, <spinning_friction .../>. A value
// the link does not give stays negative and the world's default applies.
struct LinkContact {
  double lateral = -1, rolling = -1, spinning = -1;
};

struct UrdfFile {
  std::string path;
  urdf::ModelInterfaceSharedPtr model;
  std::map<std::string, std::string> mesh_paths;
  std::map<std::string, LinkContact> contacts;  // by link name, only links with <contact>
};

// Throws orangesim::Error "PATH: MESSAGE" for unreadable files, XML or URDF errors (with
// urdfdom's own message), missing meshes and moving links without a positive mass.
UrdfFile loadUrdf(const std::string& path);

// The same for a URDF held in a string; `origin` names it in messages and its folder resolves
// relative mesh paths.
UrdfFile parseUrdf(const std::string& xml, const std::string& origin);

// The pose of link `to` in the frame of link `from` when `to` hangs below `from` on fixed joints
// only (a tool frame on a hand, say); throws Error when it does not.
Pose fixedTransform(const UrdfFile& urdf, const std::string& from, const std::string& to);

// The file a URDF's mesh filename names, relative to the URDF's folder `dir` ("file://" and
// "package://NAME/" prefixes resolved against it too), as loadUrdf finds it.
std::string resolveMeshPath(const std::string& filename, const std::string& dir);

}  // namespace orangesim::sim
