orangesim_library(dataset
  SOURCES annotation_trial.cc candidates.cc confirm.cc dataset_generation.cc dataset_merge.cc detail_layout.cc
          generate_image.cc object_family.cc scene_file.cc scene_views.cc sgt.cc solids.cc
  PUBLIC orangesim::trial orangesim::scene orangesim::render orangesim::grasp
         nlohmann_json::nlohmann_json)
