add_library(orangesim_experiment
  hold.cc
  robot_hold.cc
  judge.cc
  scenario_io.cc
)
add_library(orangesim::experiment ALIAS orangesim_experiment)
target_link_libraries(orangesim_experiment PUBLIC orangesim::sim nlohmann_json::nlohmann_json)
