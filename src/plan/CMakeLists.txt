add_library(orangesim_plan
  collision.cc
  kinematics.cc
  planner.cc
)
add_library(orangesim::plan ALIAS orangesim_plan)
find_package(ompl REQUIRED)
target_link_libraries(orangesim_plan PUBLIC orangesim::sim PRIVATE ${OMPL_LIBRARIES} fmt::fmt)
target_include_directories(orangesim_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
