add_executable(orangesim
  main.cc
  confirm_command.cc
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
  sweep_command.cc
)
# The program's own headers, through an include root of their own (src/CMakeLists.txt says why).
set(cli_root ${PROJECT_BINARY_DIR}/include/cli)
if(NOT IS_SYMLINK ${cli_root}/cli)
  file(MAKE_DIRECTORY ${cli_root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${cli_root}/cli SYMBOLIC)
endif()
target_include_directories(orangesim PRIVATE ${cli_root})
# orangesim runs networks: tcmalloc (CMakeLists.txt says why).
target_link_libraries(orangesim PRIVATE orangesim::grasp orangesim::orange orangesim::dataset
                      orangesim::scenario orangesim::experiment orangesim::sweep orangesim::proposers
                      CLI11::CLI11 ${TCMALLOC_LIBRARY})
target_compile_definitions(orangesim PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(orangesim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
