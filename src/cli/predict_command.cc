// cli: `orangesim predict` — one depth image through a model: the per-bin pictures of the
// intermediate maps, the chosen grasps drawn on the image, and grasps.json.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/commands.h"

#include "cli/options.h"
#include "core/error.h"
#include "core/units.h"
#include "grasp/image_io.h"
#include "grasp/pictures.h"
#include "orange/predictor.h"

namespace orangesim::cli {
namespace {

struct PredictArgs {
  std::string depth, model, out;
  int crop = -1;
  double fx = 0;
  int threads = 0;
  std::string precision = "fp32";
  bool overwrite = false;
  DecodeFlags decode;
};

nlohmann::json toJson(const grasp::DecodedGrasp& g) {
  return {{"bin", g.bin},
          {"score", g.score},
          {"row", g.rect.center.row},
          {"col", g.rect.center.col},
          {"angle_rad", g.rect.angle},
          {"opening_px", g.rect.opening},
          {"jaw_px", g.rect.jaw}};
}

// The intermediate maps, in the network's pixels (ORANGE models with a grasp), as OUT/maps.png.
void writeMapsPicture(const std::filesystem::path& out, const cv::Mat& depth,
                      const orange::Prediction& p) {
  grasp::OrangeDecoding d;
  d.best = *p.best;
  d.best.rect = p.view.toMap(p.best->rect);
  for (const grasp::DecodedGrasp& g : p.per_bin) {
    grasp::DecodedGrasp in_map = g;
    in_map.rect = p.view.toMap(g.rect);
    d.per_bin.push_back(in_map);
  }
  const cv::Mat network_depth = p.view.apply(depth, cv::INTER_NEAREST);
  grasp::writeImage((out / "maps.png").string(),
                    grasp::orangeStages(grasp::depthToBgr(network_depth), p.maps, d));
}

void runPredict(const PredictArgs& a) {
  // Before any work: a used folder is refused (or emptied), so no earlier maps.png stays beside
  // a new grasps.png.
  prepareOut(a.out, a.overwrite);
  const cv::Mat depth = grasp::readDepth(a.depth);
  const std::string model_folder = modelFolderOrDefault(a.model);
  orange::Model model = orange::Model::load(model_folder);
  a.decode.apply(model.card());
  const orange::Predictor predictor(model, a.threads, orange::parsePrecision(a.precision));
  orange::Prediction p;
  try {
    p = predictor.predict(depth, a.crop, a.fx);
  } catch (const Error& e) {  // the image's name, which the predictor does not know
    throw aboutFile(a.depth, e);
  }
  std::filesystem::create_directories(a.out);
  const std::filesystem::path out(a.out);

  // The chosen grasps on the camera image: each bin's best in cyan, the overall best in red.
  cv::Mat image = grasp::depthToBgr(depth);
  for (const grasp::DecodedGrasp& g : p.per_bin)
    if (g.score > 0) grasp::drawGrasp(image, g.rect, cv::Scalar(255, 255, 0));
  if (p.best) grasp::drawGrasp(image, p.best->rect, cv::Scalar(0, 0, 255));
  grasp::writeImage((out / "grasps.png").string(), image);

  const bool maps = model.card().network.heads == orange::Heads::kOrange && p.best;
  if (maps) writeMapsPicture(out, depth, p);

  nlohmann::json j = {{"depth", a.depth},
                      {"model", model_folder},
                      {"image_size", {depth.cols, depth.rows}},
                      {"units", "camera image pixels (row, col), radians"},
                      {"view",
                       {{"top", p.view.top},
                        {"left", p.view.left},
                        {"scale", p.view.scale},
                        {"size", p.view.size}}},
                      {"best", p.best ? toJson(*p.best) : nlohmann::json()}};
  j["per_bin"] = nlohmann::json::array();
  for (const grasp::DecodedGrasp& g : p.per_bin) j["per_bin"].push_back(toJson(g));
  std::ofstream((out / "grasps.json").string()) << j.dump(2) << "\n";
  if (p.best) {
    std::cout << fmt::format(
        "best grasp: bin {}, score {:.3f}, at row {:.1f} col {:.1f}, angle "
        "{:.1f} deg, opening {:.1f} px\n",
        p.best->bin, p.best->score, p.best->rect.center.row, p.best->rect.center.col,
        p.best->rect.angle * 180 / kPi, p.best->rect.opening);
  } else {
    std::cout << "no grasp found\n";
  }
  std::cout << "wrote grasps.png, grasps.json" << (maps ? ", maps.png" : "") << " to " << a.out
            << "\n";
}

}  // namespace

void addPredictCommand(CLI::App& app) {
  auto args = std::make_shared<PredictArgs>();
  CLI::App* sub = app.add_subcommand("predict", "Run a model on one depth image");
  sub->add_option("--depth", args->depth,
                  "depth image: float TIFF/EXR in metres, or 16-bit PNG/TIFF in millimetres")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--model", args->model, "model folder (default: models/default, the shipped one)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", args->out, "folder for grasps.png, maps.png and grasps.json")
      ->required();
  addOverwriteFlag(*sub, args->overwrite);
  sub->add_option("--crop", args->crop,
                  "centred square crop in pixels before resizing (0: the whole shorter side; "
                  "default: the model's own, from its card)");
  sub->add_option("--fx", args->fx,
                  "the camera's focal length in pixels: a model that crops by metres "
                  "(input_extent_m in its card) needs it to see its scale")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads", args->threads, "torch threads (0: torch's default)");
  sub->add_option("--precision", args->precision, "fp32 or bf16 arithmetic")
      ->check(CLI::IsMember({"fp32", "bf16"}))
      ->capture_default_str();
  args->decode.add(*sub);
  sub->callback([args] { runPredict(*args); });
}

}  // namespace orangesim::cli
