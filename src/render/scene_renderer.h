// render: draws a sim::World's bodies (their URDF visuals at the current link poses) and static
// boxes into the bound framebuffer: shaded colour, one integer id per drawn part, and depth.
// Meshes are uploaded once per URDF and kept; poses are read every frame. Needs a current
// GlContext, and is used on that context only.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/visual_model.h"
#include "sim/world.h"

namespace orangesim::render {

class SceneRenderer {
 public:
  SceneRenderer();  // compiles the shaders; throws orangesim::Error with the GL log on failure
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The id a part is drawn with: the body's index in world.bodies() (static boxes follow the
  // bodies, in the order they were added) and the link's name ("" for a static box).
  using IdOf = std::function<std::uint32_t(int body, const std::string& link)>;
  void draw(const sim::World& world, const Camera& camera, const IdOf& id_of);

 private:
  struct Mesh;
  struct Part {
    VisualPart visual;
    std::shared_ptr<Mesh> mesh;
  };
  const std::vector<Part>& partsOf(const sim::Body& body);
  void drawMesh(const Mesh& mesh, const Eigen::Matrix4d& world_from_mesh,
                const Eigen::Vector4f& rgba, std::uint32_t id);

  unsigned program_ = 0;
  int model_ = -1, view_projection_ = -1, normal_matrix_ = -1, colour_ = -1, id_ = -1, light_ = -1;
  std::map<std::string, std::vector<Part>> parts_;  // by URDF path
  std::shared_ptr<Mesh> unit_box_;
};

}  // namespace orangesim::render
