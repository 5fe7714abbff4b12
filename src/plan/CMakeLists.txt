add_library(orangesim_plan
  collision.cc
  kinematics.cc
)
add_library(orangesim::plan ALIAS orangesim_plan)
target_link_libraries(orangesim_plan PUBLIC orangesim::sim)
