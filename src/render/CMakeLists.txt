# sim for the world's geometry and poses only: nothing here steps the physics.
orangesim_library(render
  SOURCES camera.cc depth_camera.cc depth_noise.cc framebuffer.cc gl_context.cc scene_renderer.cc
          visual_model.cc
  PUBLIC orangesim::core orangesim::sim
  PRIVATE PkgConfig::EPOXY)
