add_library(orangesim_render
  camera.cc
  depth_camera.cc
  depth_noise.cc
  framebuffer.cc
  gl_context.cc
  scene_renderer.cc
  visual_model.cc
)
add_library(orangesim::render ALIAS orangesim_render)
# sim for the world's geometry and poses only: nothing here steps the physics.
target_link_libraries(orangesim_render PUBLIC orangesim::core orangesim::sim PRIVATE PkgConfig::EPOXY)
