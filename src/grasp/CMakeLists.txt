orangesim_library(grasp
  SOURCES cornell.cc dataset.cc evaluation.cc decode.cc image_io.cc jacquard.cc maps.cc metric.cc
          pictures.cc rasterize.cc reconstruction.cc rectangle.cc split.cc synthetic_dataset.cc
          view.cc numpy_order.cc
  PUBLIC orangesim::core ${OpenCV_LIBS}
  PRIVATE TIFF::TIFF nlohmann_json::nlohmann_json)
target_include_directories(orangesim_grasp SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
