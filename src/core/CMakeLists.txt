add_library(orangesim_core
  atomic_file.cc
  error.cc
  log.cc
  progress.cc
  config.cc
  table.cc
  worker_pool.cc
)
add_library(orangesim::core ALIAS orangesim_core)
target_include_directories(orangesim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_features(orangesim_core PUBLIC cxx_std_17)
target_link_libraries(orangesim_core PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog Threads::Threads yaml-cpp)
