add_library(orangesim_grasp
  cornell.cc
  dataset.cc
  evaluation.cc
  decode.cc
  image_io.cc
  jacquard.cc
  maps.cc
  metric.cc
  pictures.cc
  rasterize.cc
  reconstruction.cc
  rectangle.cc
  split.cc
  synthetic_dataset.cc
  view.cc
)
add_library(orangesim::grasp ALIAS orangesim_grasp)
target_link_libraries(orangesim_grasp PUBLIC orangesim::core ${OpenCV_LIBS} PRIVATE TIFF::TIFF)
target_include_directories(orangesim_grasp SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
