# libtorch stays behind the detail_ headers; its headers are system headers (no -Wall noise).
orangesim_library(orange
  SOURCES ablation.cc detail_batches.cc detail_loss.cc detail_networks.cc detail_onednn.cc detail_tensors.cc
          evaluate.cc model.cc network.cc precision.cc predictor.cc preprocess.cc schedule.cc
          trainer.cc
  PUBLIC orangesim::grasp nlohmann_json::nlohmann_json ${TORCH_LIBRARIES}
  PRIVATE ${DNNL_LIBRARY})
target_include_directories(orangesim_orange SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
