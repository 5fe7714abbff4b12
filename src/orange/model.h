// orange: a model on disk and in memory: the network's weights (model.pt, torch::save) and a JSON
// card beside them (card.json: backbone, widths, bins, input size, map options, training data,
// scores). Loading checks the weights against the card and names what does not match. No libtorch
// in this header.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "grasp/dataset.h"
#include "grasp/maps.h"
#include "grasp/split.h"
#include "orange/loss_switches.h"
#include "orange/network.h"

namespace orangesim::orange {

struct ModelCard {
  NetworkSpec network;
  int input_size = 320;  // S
  // Camera pixels of the centred square the network sees, resized to S (0: the whole shorter
  // side). A simulated view centred on its object trains on its middle, where the object is.
  int input_crop = 0;
  // When above 0 the crop is metric instead (m): the side of the square the network sees at the
  // depth of the image's middle (its pixels: input_extent * fx / depth), so that one model sees
  // the same scale through any camera. It needs the camera's focal length for every image.
  double input_extent = 0;
  double width_scale = 150.0;  // map pixels that W = 1 stands for
  // The depth it was trained on: the renderer's perfect depth or a sensor's (a set's
  // _stereo_depth.tiff). `eval` and `sgt` read a set's images of that kind unless told otherwise.
  grasp::DepthSource input_depth = grasp::DepthSource::kPerfect;
  // ORANGE heads: GG-CNN's filter on each bin's maps before the argmax, in pixels (0: the paper's
  // raw argmax; grasp::OrangeDecodeOptions).
  double decode_sigma = 0;
  // How its ground-truth maps were drawn and which loss terms it trained with. Inference leaves
  // sigma(Gamma) or sigma(O) out of the final quality when their terms were off (untrained heads).
  bool soft_quality = true;
  grasp::JawChoice jaw = grasp::JawChoice::kSmallest;
  LossSwitches loss;
  std::string training_data;  // what it was trained on (free text: dataset folder, split)
  // FNV-1a 64 of model.pt as 16 hex digits, written by Model::save and checked by Model::load
  // (damaged or swapped weights are an error); "" in a card written before it: not checked.
  std::string weights_digest;
  nlohmann::json scores = nlohmann::json::object();   // e.g. {"iou_0.25": 0.89}
  nlohmann::json options = nlohmann::json::object();  // training options, as given

  // The ground-truth map options this model trains against (S, N, Q, jaw, width scale).
  grasp::MapOptions mapOptions() const;
  // The split the model was trained with (options.split), so that "test" is what it never saw.
  grasp::SplitOptions trainingSplit() const;

  nlohmann::json toJson() const;
  // Throws orangesim::Error naming `origin` and the key for a malformed card.
  static ModelCard fromJson(const nlohmann::json& j, const std::string& origin);
};

class Model {
 public:
  // A fresh network with initial weights (seeded by torch's global seed).
  explicit Model(const ModelCard& card);
  ~Model();
  Model(Model&&) noexcept;
  Model& operator=(Model&&) noexcept;

  // Reads DIR/card.json and DIR/model.pt. Throws orangesim::Error for missing files, a bad card,
  // or weights that do not fit the card's network (naming the first parameter that differs).
  static Model load(const std::string& dir);
  // Writes DIR/card.json and DIR/model.pt (the folder is created).
  void save(const std::string& dir) const;
  // Copies the weights of the model in DIR into this one (a warm start, as the paper fine-tunes on
  // Cornell from Jacquard weights, or going back to the best epoch). The card stays this model's.
  // Throws Error naming the first parameter that does not fit.
  void loadWeights(const std::string& dir);

  const ModelCard& card() const { return card_; }
  ModelCard& card() { return card_; }
  std::int64_t parameterCount() const;

  struct Impl;  // the torch network (detail_model.h)
  Impl& impl() const { return *impl_; }

 private:
  ModelCard card_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orangesim::orange
