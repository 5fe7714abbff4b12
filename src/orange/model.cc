#include "orange/model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"
#include "orange/detail_model.h"

namespace orangesim::orange {

namespace fs = std::filesystem;

grasp::SplitOptions ModelCard::trainingSplit() const {
  grasp::SplitOptions s;
  const nlohmann::json split = options.value("split", nlohmann::json::object());
  s.train = split.value("train", s.train);
  s.val = split.value("val", s.val);
  s.val_is_test = split.value("val_is_test", s.val_is_test);
  return s;
}

grasp::MapOptions ModelCard::mapOptions() const {
  grasp::MapOptions m;
  m.size = input_size;
  m.bins = network.heads == Heads::kOrange ? network.bins : 1;
  m.soft_quality = soft_quality;
  m.jaw = jaw;
  m.width_scale = width_scale;
  return m;
}

nlohmann::json ModelCard::toJson() const {
  return {{"format", "orangesim model 1"},
          {"backbone", toString(network.backbone)},
          {"maps", toString(network.heads)},
          {"bins", network.bins},
          {"unet_width", network.unet_width},
          {"input_size", input_size},
          {"input_crop", input_crop},
          {"input_extent_m", input_extent},
          {"input_depth", grasp::toString(input_depth)},
          {"width_scale", width_scale},
          {"weights_fnv1a", weights_digest},
          {"decode_sigma", decode_sigma},
          {"soft_quality", soft_quality},
          {"jaw", grasp::toString(jaw)},
          {"loss",
           {{"regression", loss.regression},
            {"orientation", loss.orientation},
            {"graspability", loss.graspability},
            {"attention", loss.attention},
            {"masked_geometry", loss.masked_geometry}}},
          {"training_data", training_data},
          {"scores", scores},
          {"options", options}};
}

ModelCard ModelCard::fromJson(const nlohmann::json& j, const std::string& origin) {
  ModelCard c;
  auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw Error(origin + ": the model card has no '" + key + "'");
    return j.at(key);
  };
  try {
    c.network.backbone = parseBackbone(field("backbone").get<std::string>());
    c.network.heads = parseHeads(field("maps").get<std::string>());
    c.network.bins = field("bins").get<int>();
    c.network.unet_width = j.value("unet_width", c.network.unet_width);
    c.input_size = field("input_size").get<int>();
    c.input_crop = j.value("input_crop", 0);
    if (c.input_crop < 0) throw Error("input_crop must be 0 or more pixels");
    c.input_extent = j.value("input_extent_m", 0.0);
    if (!(c.input_extent >= 0 && c.input_extent < 10))
      throw Error("input_extent_m must be 0 (a pixel crop) or a side in metres");
    c.input_depth = grasp::parseDepthSource(j.value("input_depth", std::string("perfect")));
    c.width_scale = j.value("width_scale", c.width_scale);
    if (!(c.width_scale > 0 && c.width_scale <= 1e4))
      throw Error("width_scale must be in (0, 10000] map pixels for W = 1");
    c.decode_sigma = j.value("decode_sigma", c.decode_sigma);
    if (!(c.decode_sigma >= 0 && c.decode_sigma <= 100))
      throw Error("decode_sigma must be in [0, 100] pixels");
    c.weights_digest = j.value("weights_fnv1a", std::string());
    c.soft_quality = j.value("soft_quality", c.soft_quality);
    c.jaw = grasp::parseJawChoice(j.value("jaw", std::string("smallest")));
    const nlohmann::json loss = j.value("loss", nlohmann::json::object());
    c.loss.regression = loss.value("regression", true);
    c.loss.orientation = loss.value("orientation", true);
    c.loss.graspability = loss.value("graspability", true);
    c.loss.attention = loss.value("attention", true);
    c.loss.masked_geometry = loss.value("masked_geometry", false);
    c.training_data = j.value("training_data", std::string());
    c.scores = j.value("scores", nlohmann::json::object());
    c.options = j.value("options", nlohmann::json::object());
    c.network.check();
  } catch (const nlohmann::json::exception& e) {
    throw Error(origin + ": bad model card: " + e.what());
  } catch (const Error& e) {
    throw Error(origin + ": " + e.what());
  }
  return c;
}

Model::Model(const ModelCard& card) : card_(card), impl_(std::make_unique<Impl>()) {
  // GG-CNN2 halves the image twice and the U-Net four times; the decoders must land on S again.
  const int multiple = card.network.backbone == Backbone::kGgCnn2 ? 4 : 16;
  if (card.input_size < multiple || card.input_size % multiple != 0)
    throw Error("model: input size " + std::to_string(card.input_size) +
                " px must be a multiple of " + std::to_string(multiple) + " for " +
                toString(card.network.backbone));
  impl_->network = internal::makeNetwork(card.network);
}

Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

std::int64_t Model::parameterCount() const { return internal::parameterCount(*impl_->network); }

void Model::save(const std::string& dir) const {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the model folder: " + ec.message());
  // Each file is written beside its final name and renamed over it, so an interrupted save
  // leaves the previous model whole. The weights go first: the card carries their checksum.
  // One flat archive of dotted names ("encoder.0.weight"), which load() checks one by one.
  // NCHW whatever layout the network trains in, so that the files do not depend on it.
  torch::NoGradGuard no_grad;
  torch::serialize::OutputArchive archive;
  for (const auto& p : impl_->network->named_parameters())
    archive.write(p.key(), p.value().contiguous());
  for (const auto& b : impl_->network->named_buffers())
    archive.write(b.key(), b.value().contiguous(), true);
  try {
    archive.save_to(dir + "/model.pt.tmp");
  } catch (const c10::Error& e) {
    throw Error(dir + "/model.pt: cannot write: " + e.what_without_backtrace());
  }
  ModelCard card = card_;
  card.weights_digest = digestHex(readTextFile(dir + "/model.pt.tmp", "weights"));
  {
    std::ofstream out(dir + "/card.json.tmp");
    out << card.toJson().dump(2) << "\n";
    if (!out) throw Error(dir + "/card.json: cannot write");
  }
  moveIntoPlace(dir + "/model.pt.tmp", dir + "/model.pt");
  moveIntoPlace(dir + "/card.json.tmp", dir + "/card.json");
}

namespace {

std::string shapeOf(const torch::Tensor& t) {
  std::ostringstream s;
  s << t.sizes();
  return s.str();
}

// Reads DIR/model.pt and copies every parameter and buffer of `network` from it, after checking
// names and shapes, so a mismatch says what differs instead of failing inside torch. `what`
// names the network for the message.
void copyWeights(const std::string& dir, internal::NetworkImpl& network, const std::string& what,
                 const std::string& digest) {
  const std::string weights = dir + "/model.pt";
  if (!fs::exists(weights)) throw Error(weights + ": no weights beside the card");
  if (!digest.empty()) {
    const std::string found = digestHex(readTextFile(weights, "weights"));
    if (found != digest)
      throw Error(weights + ": its checksum " + found + " is not the card's " + digest +
                  " (the file is damaged, or not this card's weights)");
  }
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(weights);
  } catch (const c10::Error& e) {
    throw Error(weights + ": cannot read the weights: " + e.what_without_backtrace());
  }
  torch::NoGradGuard no_grad;
  auto copyInto = [&](const std::string& name, torch::Tensor& target) {
    torch::Tensor stored;
    if (!archive.try_read(name, stored))
      throw Error(weights + ": has no '" + name + "', which " + what + " needs");
    if (stored.sizes() != target.sizes())
      throw Error(weights + ": '" + name + "' is " + shapeOf(stored) + " but " + what + " needs " +
                  shapeOf(target));
    target.copy_(stored);
  };
  for (auto& p : network.named_parameters()) copyInto(p.key(), p.value());
  for (auto& b : network.named_buffers()) copyInto(b.key(), b.value());
}

std::string describe(const ModelCard& card) {
  return "(" + toString(card.network.backbone) + ", " + toString(card.network.heads) + " maps, " +
         std::to_string(card.network.bins) + " bins)";
}

ModelCard readCard(const std::string& dir) {
  const std::string card_path = dir + "/card.json";
  std::ifstream in(card_path);
  if (!in) throw Error(card_path + ": no model card (is " + dir + " a model folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(card_path + ": not JSON: " + e.what());
  }
  return ModelCard::fromJson(j, card_path);
}

}  // namespace

Model Model::load(const std::string& dir) {
  Model model(readCard(dir));
  copyWeights(dir, *model.impl_->network, "the card " + describe(model.card_),
              model.card_.weights_digest);
  return model;
}

void Model::loadWeights(const std::string& dir) {
  const ModelCard stored = readCard(dir);  // a clear error when DIR is not a model folder
  copyWeights(dir, *impl_->network, "this model " + describe(card_), stored.weights_digest);
}

}  // namespace orangesim::orange
