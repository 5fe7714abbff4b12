orangesim_library(scene
  SOURCES effector.cc free_effector.cc morphology.cc robot_model.cc robot_scene.cc robot_view.cc
  PUBLIC orangesim::sim orangesim::plan
  PRIVATE fmt::fmt)
