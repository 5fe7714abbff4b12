// Test fixtures for the controllers' tests: the project's URDFs by relative path, and a fixed
// post to close a gripper or hand on.
#pragma once

#include <string>

#include "sim/urdf_loader.h"

namespace orangesim::sim::fixture {

inline UrdfFile project(const std::string& path) {
  return loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/" + path);
}

// A fixed post: a box or a z-axis cylinder (`geometry` is the URDF's geometry element).
inline UrdfFile post(const std::string& geometry) {
  return parseUrdf(
      "<robot name='post'><link name='post'><inertial><mass value='1'/><inertia ixx='1' ixy='0' "
      "ixz='0' iyy='1' iyz='0' izz='1'/></inertial><collision><geometry>" +
          geometry + "</geometry></collision></link></robot>",
      "post.urdf");
}

}  // namespace orangesim::sim::fixture
