#include "orange/model.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "orange/detail_model.h"

namespace orangesim::orange {

namespace fs = std::filesystem;

nlohmann::json ModelCard::toJson() const {
  return {{"format", "orangesim model 1"},
          {"backbone", toString(network.backbone)},
          {"maps", toString(network.heads)},
          {"bins", network.bins},
          {"unet_width", network.unet_width},
          {"input_size", input_size},
          {"width_scale", width_scale},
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
    c.width_scale = j.value("width_scale", c.width_scale);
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
  std::ofstream card(dir + "/card.json");
  card << card_.toJson().dump(2) << "\n";
  if (!card) throw Error(dir + "/card.json: cannot write");
  // One flat archive of dotted names ("encoder.0.weight"), which load() checks one by one.
  torch::serialize::OutputArchive archive;
  for (const auto& p : impl_->network->named_parameters()) archive.write(p.key(), p.value());
  for (const auto& b : impl_->network->named_buffers()) archive.write(b.key(), b.value(), true);
  try {
    archive.save_to(dir + "/model.pt");
  } catch (const c10::Error& e) {
    throw Error(dir + "/model.pt: cannot write: " + e.what_without_backtrace());
  }
}

namespace {

std::string shapeOf(const torch::Tensor& t) {
  std::ostringstream s;
  s << t.sizes();
  return s.str();
}

}  // namespace

Model Model::load(const std::string& dir) {
  const std::string card_path = dir + "/card.json", weights = dir + "/model.pt";
  std::ifstream in(card_path);
  if (!in) throw Error(card_path + ": no model card (is " + dir + " a model folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(card_path + ": not JSON: " + e.what());
  }
  Model model(ModelCard::fromJson(j, card_path));
  if (!fs::exists(weights)) throw Error(weights + ": no weights beside the card");
  // Read every stored tensor, then compare names and shapes with the card's network before
  // copying, so a mismatch says what differs instead of failing inside torch.
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(weights);
  } catch (const c10::Error& e) {
    throw Error(weights + ": cannot read the weights: " + e.what_without_backtrace());
  }
  const std::string what = "the card (" + toString(model.card_.network.backbone) + ", " +
                           toString(model.card_.network.heads) + " maps, " +
                           std::to_string(model.card_.network.bins) + " bins)";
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
  for (auto& p : model.impl_->network->named_parameters()) copyInto(p.key(), p.value());
  for (auto& b : model.impl_->network->named_buffers()) copyInto(b.key(), b.value());
  return model;
}

}  // namespace orangesim::orange
