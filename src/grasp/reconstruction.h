// grasp: the map-reconstruction experiment (the paper's Table I): for every image, build the
// GG-CNN and ORANGE maps from its annotations, decode them as a perfect regressor would, and
// score the decoded grasp against the annotations.
#pragma once

#include <functional>
#include <string>

#include "core/table.h"
#include "grasp/dataset.h"
#include "grasp/decode.h"
#include "grasp/maps.h"
#include "grasp/metric.h"

namespace orangesim::grasp {

struct ReconstructionOptions {
  MapOptions maps;
  GgcnnDecodeOptions ggcnn;
  MatchOptions match;
  HitRule rule = HitRule::kStrict;
  int crop = -1;          // square crop in image pixels; -1: 0 (whole image) for Jacquard,
                          // 300 around the grasps for Cornell (GG-CNN's protocol)
  int threads = 0;        // 0: all cores
  std::size_t limit = 0;  // first N images only; 0: all
  int pictures = 0;       // map pictures for the first N images, written to picture_dir
  std::string picture_dir;
  bool progress = true;  // progress bar (drawn only on a terminal)
};

struct ReconstructionResult {
  Accuracy orange;
  Accuracy ggcnn;
  std::size_t images = 0;     // scored images
  std::size_t no_grasps = 0;  // images without any annotation, left out
  long rectangles = 0;        // annotation lines read
  int skipped_nan = 0;        // Cornell rectangles with NaN corners
  double seconds = 0;         // wall time of the whole run
  double imagesPerSecond() const { return seconds > 0 ? double(images + no_grasps) / seconds : 0; }
};

// Runs the experiment; throws Error (naming the file) on the first unreadable annotation.
ReconstructionResult reconstructDataset(const Dataset& dataset,
                                        const ReconstructionOptions& options);

// The best decoded grasp of each representation for one image, in image pixels, scored.
struct ImageScores {
  double orange_iou = 0;
  double ggcnn_iou = 0;
};
ImageScores reconstructImage(const std::vector<GraspRect>& rects, cv::Size image_size,
                             const ReconstructionOptions& options, MapBuilder& builder,
                             OrangeMaps& orange, GgcnnMaps& ggcnn);

// Rows "ggcnn" and "orange", columns iou_0.25, iou_0.30, iou_0.50 as fractions.
Table reconstructionCsvTable(const ReconstructionResult& r);
// The same as percentages, with the paper's Jacquard figures beside them.
Table reconstructionReportTable(const ReconstructionResult& r);

}  // namespace orangesim::grasp
