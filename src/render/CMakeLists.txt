add_library(orangesim_render
  framebuffer.cc
  gl_context.cc
)
add_library(orangesim::render ALIAS orangesim_render)
target_link_libraries(orangesim_render PUBLIC orangesim::core PRIVATE PkgConfig::EPOXY)
