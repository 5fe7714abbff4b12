// orange (internal): the training data as the trainer takes it: images prepared once for the
// network (and kept while they fit a memory budget), and batches of prepared images with their
// target maps. Used by trainer.cc only.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/dataset.h"
#include "grasp/maps.h"
#include "grasp/view.h"
#include "orange/detail_loss.h"
#include "orange/detail_tensors.h"
#include "orange/model.h"

namespace orangesim::orange::internal {

// An image as the network takes it, with its annotations in image pixels.
struct PreparedImage {
  cv::Mat depth;  // S x S, in [-1, 1]
  grasp::ImageView view;
  std::vector<grasp::GraspRect> grasps;
};

// Images are prepared once (TIFF decoding, inpainting and resizing cost more than a training
// step's share) and kept while they fit in `budget_bytes`; the rest are prepared when used.
class ImageCache {
 public:
  // `crop` pixels of each image, or when `extent` > 0 that many metres (metricCrop, each image's
  // focal length from the dataset).
  ImageCache(const grasp::Dataset& dataset, int size, int crop, double extent,
             std::size_t budget_bytes)
      : dataset_(dataset),
        size_(size),
        crop_(crop),
        extent_(extent),
        budget_(budget_bytes),
        images_(dataset.size()) {}

  // Image `index` of the dataset, prepared; valid until the next call when past the budget.
  const PreparedImage& get(int index);

 private:
  PreparedImage prepare(int index) const;

  const grasp::Dataset& dataset_;
  int size_, crop_;
  double extent_;
  std::size_t budget_, used_ = 0;
  std::vector<std::optional<PreparedImage>> images_;
  PreparedImage scratch_;
};

// `count` indices spread evenly over `all` (all of them for 0 or more than there are).
std::vector<int> spread(const std::vector<int>& all, int count);

struct Batch {
  torch::Tensor depth;
  internal::Targets targets;
  // Each item's view and annotations (image pixels), for scoring its decoded grasp without
  // asking the cache again (past its budget that would prepare the image twice).
  std::vector<grasp::ImageView> views;
  std::vector<std::vector<grasp::GraspRect>> grasps;
};

// The batch of images indices[begin, end) with their targets for the card's heads.
Batch makeBatch(ImageCache& cache, grasp::MapBuilder& builder, const ModelCard& card,
                const std::vector<int>& indices, std::size_t begin, std::size_t end);

// A dataset as a model card names it: the folder's name and, for a set made by `dataset
// generate`, the options (seed included) its generation.json records, which make it again
// anywhere; never a path of this machine.
std::string datasetDescription(const std::string& folder);

}  // namespace orangesim::orange::internal
