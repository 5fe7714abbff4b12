add_library(orangesim_orange
  ablation.cc
  detail_loss.cc
  detail_networks.cc
  detail_onednn.cc
  detail_tensors.cc
  evaluate.cc
  model.cc
  network.cc
  precision.cc
  predictor.cc
  preprocess.cc
  schedule.cc
  trainer.cc
)
add_library(orangesim::orange ALIAS orangesim_orange)
# libtorch stays behind the detail_ headers; its headers are system headers (no -Wall noise).
target_link_libraries(orangesim_orange PUBLIC orangesim::grasp nlohmann_json::nlohmann_json
                      ${TORCH_LIBRARIES} PRIVATE ${DNNL_LIBRARY})
target_include_directories(orangesim_orange SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
