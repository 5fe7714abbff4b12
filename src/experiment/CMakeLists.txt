orangesim_library(experiment
  SOURCES render_scene.cc robot_experiment.cc summary.cc
  PUBLIC orangesim::scenario orangesim::trial orangesim::render)
