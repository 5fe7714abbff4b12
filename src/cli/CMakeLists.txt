add_executable(orangesim
  main.cc
  dataset_command.cc
  eval_command.cc
  maps_command.cc
  options.cc
)
target_link_libraries(orangesim PRIVATE orangesim::grasp CLI11::CLI11)
set_target_properties(orangesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
