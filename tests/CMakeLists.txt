find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library, mirroring src/ (tests/<lib>/<file>_test.cc).
function(orangesim_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ORANGESIM_BINARY="$<TARGET_FILE:orangesim>"
    ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_LABEL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${T_LABEL})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

orangesim_test(core_test
  SOURCES core/progress_test.cc core/table_test.cc core/rng_test.cc core/config_test.cc
          core/worker_pool_test.cc
  LIBS orangesim::core)

orangesim_test(grasp_test
  SOURCES grasp/rectangle_test.cc grasp/maps_test.cc grasp/decode_test.cc grasp/metric_test.cc
          grasp/formats_test.cc grasp/reconstruction_test.cc grasp/evaluation_test.cc
          grasp/split_test.cc
  LIBS orangesim::grasp)

orangesim_test(sim_test
  SOURCES sim/urdf_loader_test.cc sim/world_test.cc sim/mesh_test.cc sim/models_test.cc
          sim/controllers_test.cc sim/ycb_object_test.cc sim/solver_rows_test.cc
  LIBS orangesim::sim)

orangesim_test(plan_test
  SOURCES plan/kinematics_test.cc plan/collision_test.cc plan/planner_test.cc
  LIBS orangesim::plan)

orangesim_test(render_test
  SOURCES render/gl_context_test.cc render/camera_test.cc render/depth_camera_test.cc
          render/depth_noise_test.cc
  LIBS orangesim::render)

orangesim_test(orange_test
  SOURCES orange/network_test.cc orange/preprocess_test.cc orange/loss_test.cc
          orange/model_test.cc orange/predictor_test.cc orange/schedule_test.cc
          orange/ablation_test.cc orange/onednn_test.cc
  LIBS orangesim::orange ${TCMALLOC_LIBRARY})

orangesim_test(orange_training_test
  SOURCES orange/overfit_test.cc orange/trainer_test.cc
  LIBS orangesim::orange ${TCMALLOC_LIBRARY}
  LABEL slow)

orangesim_test(experiment_test
  SOURCES experiment/hold_test.cc experiment/robot_hold_test.cc experiment/render_scene_test.cc
          experiment/object_family_test.cc experiment/dataset_generation_test.cc
          experiment/robot_scene_test.cc experiment/robot_trial_test.cc
          experiment/grasp_candidates_test.cc
  LIBS orangesim::experiment orangesim::plan
  LABEL slow)

orangesim_test(cli_test
  SOURCES cli/cli_test.cc
  LIBS orangesim::core)
add_dependencies(cli_test orangesim)

if(ORANGESIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(maps_benchmark benchmark/maps_benchmark.cc)
  target_link_libraries(maps_benchmark PRIVATE orangesim::grasp benchmark::benchmark)
  add_executable(sim_benchmark benchmark/sim_benchmark.cc)
  target_link_libraries(sim_benchmark PRIVATE orangesim::experiment benchmark::benchmark)
  target_compile_definitions(sim_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(orange_benchmark benchmark/orange_benchmark.cc)
  target_link_libraries(orange_benchmark PRIVATE orangesim::orange benchmark::benchmark
                        ${TCMALLOC_LIBRARY})
  add_executable(plan_benchmark benchmark/plan_benchmark.cc)
  target_link_libraries(plan_benchmark PRIVATE orangesim::plan orangesim::experiment
                        benchmark::benchmark)
  target_compile_definitions(plan_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(render_benchmark benchmark/render_benchmark.cc)
  target_link_libraries(render_benchmark PRIVATE orangesim::experiment benchmark::benchmark)
  target_compile_definitions(render_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
