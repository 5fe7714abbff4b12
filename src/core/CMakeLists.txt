orangesim_library(core
  SOURCES atomic_file.cc error.cc folder_claim.cc jsonl.cc log.cc output_folder.cc progress.cc
          config.cc table.cc
          text_file.cc
          worker_pool.cc
  PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog Threads::Threads yaml-cpp
         nlohmann_json::nlohmann_json)
