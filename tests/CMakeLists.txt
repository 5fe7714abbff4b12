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
          core/worker_pool_test.cc core/atomic_file_test.cc core/clock_test.cc core/error_test.cc
          core/log_test.cc core/pose_test.cc core/units_test.cc core/jsonl_test.cc
          core/text_file_test.cc core/folder_claim_test.cc core/output_folder_test.cc
  LIBS orangesim::core)

orangesim_test(grasp_test
  SOURCES grasp/rectangle_test.cc grasp/maps_test.cc grasp/decode_test.cc grasp/metric_test.cc
          grasp/jacquard_test.cc grasp/cornell_test.cc
          grasp/dataset_test.cc grasp/image_io_test.cc grasp/reconstruction_test.cc grasp/evaluation_test.cc
          grasp/split_test.cc grasp/synthetic_dataset_test.cc grasp/parse_number_test.cc
          grasp/view_test.cc grasp/rasterize_test.cc grasp/pictures_test.cc grasp/numpy_order_test.cc
  LIBS orangesim::grasp)

orangesim_test(sim_test
  SOURCES sim/urdf_loader_test.cc sim/world_test.cc sim/mesh_test.cc sim/models_test.cc
          sim/joint_controller_test.cc sim/gripper_controller_test.cc
          sim/hand_controller_test.cc sim/body_test.cc sim/bullet_convert_test.cc
          sim/scene_test.cc sim/world_settings_test.cc sim/ycb_object_test.cc sim/solver_rows_test.cc
          sim/urdf_edit_test.cc
  LIBS orangesim::sim)

orangesim_test(plan_test
  SOURCES plan/kinematics_test.cc plan/collision_test.cc plan/planner_test.cc
          plan/cartesian_path_test.cc
  LIBS orangesim::plan)

orangesim_test(render_test
  SOURCES render/gl_context_test.cc render/camera_test.cc render/depth_camera_test.cc
          render/depth_noise_test.cc render/framebuffer_test.cc render/visual_model_test.cc
          render/scene_renderer_test.cc
  LIBS orangesim::render)

orangesim_test(orange_test
  SOURCES orange/network_test.cc orange/preprocess_test.cc orange/loss_test.cc
          orange/model_test.cc orange/predictor_test.cc orange/schedule_test.cc
          orange/ablation_test.cc orange/onednn_test.cc orange/evaluate_test.cc
          orange/precision_test.cc orange/loss_switches_test.cc
  # render: the metric crop's test builds its depth through a camera model.
  LIBS orangesim::orange orangesim::render ${TCMALLOC_LIBRARY})

orangesim_test(orange_training_test
  SOURCES orange/overfit_test.cc orange/trainer_test.cc
  LIBS orangesim::orange ${TCMALLOC_LIBRARY}
  LABEL slow)

orangesim_test(scene_test
  SOURCES scene/robot_model_test.cc scene/robot_scene_test.cc scene/robot_view_test.cc
          scene/effector_test.cc scene/free_effector_test.cc scene/morphology_test.cc
  LIBS orangesim::scene orangesim::render
  LABEL slow)

orangesim_test(trial_test
  SOURCES trial/hold_test.cc trial/robot_hold_test.cc trial/robot_trial_test.cc
          trial/placement_test.cc trial/arm_grasp_test.cc trial/arm_motion_test.cc
          trial/execution_test.cc trial/judge_test.cc trial/perception_test.cc
          trial/pictures_test.cc trial/feasibility_test.cc trial/grasp_quality_test.cc
          trial/disturbance_test.cc trial/variants_test.cc
  LIBS orangesim::trial orangesim::scenario orangesim::proposers
  LABEL slow)

orangesim_test(dataset_test
  SOURCES dataset/solids_test.cc dataset/object_family_test.cc dataset/dataset_generation_test.cc
          dataset/scene_file_test.cc dataset/candidates_test.cc dataset/annotation_trial_test.cc
          dataset/sgt_test.cc dataset/scene_views_test.cc dataset/confirm_test.cc
          dataset/dataset_merge_test.cc
  LIBS orangesim::dataset orangesim::proposers
  LABEL slow)

orangesim_test(scenario_test
  SOURCES scenario/hold_file_test.cc scenario/experiment_file_test.cc scenario/readers_test.cc
          scenario/records_test.cc scenario/settings_doc_test.cc scenario/expectations_test.cc
  LIBS orangesim::scenario)

orangesim_test(proposers_test
  SOURCES proposers/orange_proposer_test.cc proposers/recorded_test.cc
          proposers/conformance_test.cc
  LIBS orangesim::proposers ${TCMALLOC_LIBRARY})

orangesim_test(experiment_test
  SOURCES experiment/render_scene_test.cc experiment/robot_experiment_test.cc
          experiment/summary_test.cc
  LIBS orangesim::experiment orangesim::proposers
  LABEL slow)

orangesim_test(sweep_test
  SOURCES sweep/sweep_file_test.cc sweep/sweep_run_test.cc sweep/sweep_report_test.cc
  LIBS orangesim::sweep)

orangesim_test(cli_test
  SOURCES cli/cli_test.cc
  LIBS orangesim::core)
add_dependencies(cli_test orangesim)

# The bad-input corpus (tests/bad-input/cases.yaml), one test a case.
orangesim_test(bad_input_test
  SOURCES cli/bad_input_test.cc
  LIBS orangesim::core)
add_dependencies(bad_input_test orangesim)

# SIGKILLs at random moments of run and dataset generate, resumed to the uninterrupted result.
orangesim_test(kill_test
  SOURCES cli/kill_test.cc
  LIBS orangesim::core nlohmann_json::nlohmann_json
  LABEL slow)
add_dependencies(kill_test orangesim)

# The cluster path of sweeps and dataset generation on a real one-node Slurm cluster (about
# 25 s; root).
add_test(NAME Slurm.ShardedSweepsAndDatasetsEqualTheLocalRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:orangesim>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Slurm.ShardedSweepsAndDatasetsEqualTheLocalRuns
                     PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 300)

# The layout rules of src/ (scripts/check_layout.py).
orangesim_test(layout_test
  SOURCES layout/layout_test.cc
  LIBS orangesim::core)

# The holds and the robot experiment held to their records (about 3 minutes on two cores).
orangesim_test(golden_test
  SOURCES cli/golden_records_test.cc
  LIBS orangesim::core orangesim::orange nlohmann_json::nlohmann_json
  LABEL slow)
add_dependencies(golden_test orangesim)

if(ORANGESIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(maps_benchmark benchmark/maps_benchmark.cc)
  target_link_libraries(maps_benchmark PRIVATE orangesim::grasp benchmark::benchmark)
  add_executable(sim_benchmark benchmark/sim_benchmark.cc)
  target_link_libraries(sim_benchmark PRIVATE orangesim::scenario orangesim::trial
                        benchmark::benchmark)
  target_compile_definitions(sim_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(orange_benchmark benchmark/orange_benchmark.cc)
  target_link_libraries(orange_benchmark PRIVATE orangesim::orange benchmark::benchmark
                        ${TCMALLOC_LIBRARY})
  add_executable(plan_benchmark benchmark/plan_benchmark.cc)
  target_link_libraries(plan_benchmark PRIVATE orangesim::plan orangesim::scene
                        benchmark::benchmark)
  target_compile_definitions(plan_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(render_benchmark benchmark/render_benchmark.cc)
  target_link_libraries(render_benchmark PRIVATE orangesim::scene orangesim::render
                        benchmark::benchmark)
  target_compile_definitions(render_benchmark PRIVATE ORANGESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(ORANGESIM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
