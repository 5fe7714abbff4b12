add_library(orangesim_experiment
  dataset_generation.cc
  free_effector.cc
  grasp_candidates.cc
  grasp_trial.cc
  hold.cc
  robot_hold.cc
  robot_scene.cc
  judge.cc
  object_family.cc
  render_scene.cc
  robot_view.cc
  scenario_io.cc
  robot_experiment.cc
  robot_trial.cc
  sgt.cc
  solids.cc
)
add_library(orangesim::experiment ALIAS orangesim_experiment)
target_link_libraries(orangesim_experiment PUBLIC orangesim::sim orangesim::render orangesim::grasp orangesim::plan
                      nlohmann_json::nlohmann_json)
