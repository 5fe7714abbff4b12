find_package(ompl REQUIRED)
orangesim_library(plan
  SOURCES cartesian_path.cc collision.cc kinematics.cc planner.cc
  PUBLIC orangesim::sim
  PRIVATE ${OMPL_LIBRARIES} fmt::fmt)
target_include_directories(orangesim_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
