add_executable(orangesim
  main.cc
  dataset_command.cc
  eval_command.cc
  hold_command.cc
  maps_command.cc
  render_command.cc
  train_command.cc
  predict_command.cc
  ablation_command.cc
  options.cc
  run_command.cc
  sgt_command.cc
)
# orangesim runs networks: tcmalloc (CMakeLists.txt says why).
target_link_libraries(orangesim PRIVATE orangesim::grasp orangesim::experiment orangesim::orange
                      CLI11::CLI11 ${TCMALLOC_LIBRARY})
target_compile_definitions(orangesim PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(orangesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
