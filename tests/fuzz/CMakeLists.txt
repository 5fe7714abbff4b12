# libFuzzer targets (ORANGESIM_BUILD_FUZZERS, clang): one a reader of user files. scripts/sanitize.sh
# runs each for a bounded time on its seed corpus (corpus/NAME/).
function(orangesim_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

orangesim_fuzzer(fuzz_jacquard LIBS orangesim::grasp)
orangesim_fuzzer(fuzz_cornell LIBS orangesim::grasp)
orangesim_fuzzer(fuzz_predictions LIBS orangesim::grasp)
orangesim_fuzzer(fuzz_scenario LIBS orangesim::scenario)
orangesim_fuzzer(fuzz_urdf LIBS orangesim::sim)
