add_library(orangesim_sim
  urdf_loader.cc
)
add_library(orangesim::sim ALIAS orangesim_sim)
target_link_libraries(orangesim_sim PUBLIC orangesim::core urdfdom::urdfdom_model)
