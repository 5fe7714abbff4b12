#include "orange/ablation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/config.h"
#include "core/error.h"
#include "core/log.h"
#include "orange/evaluate.h"

namespace orangesim::orange {

namespace fs = std::filesystem;

namespace {

// The keys a variant (or the base) may set, over the trainer's defaults.
void applyKeys(const Config& c, AblationVariant& v) {
  c.allowOnly({"backbone",       "maps",         "bins",        "unet_width",
               "size",           "epochs",       "batch",       "lr",
               "schedule",       "split",        "val_is_test", "max_train_images",
               "max_val_images", "threads",      "seed",        "regression",
               "orientation",    "graspability", "attention",   "masked_geometry",
               "soft_quality",   "jaw",          "precision",   "crop",
               "extent",         "depth",        "group",       "paper_iou_25",
               "paper_iou_30"});
  TrainOptions& o = v.train;
  ModelCard& card = o.card;
  try {
    if (c.has("backbone")) card.network.backbone = parseBackbone(c.text("backbone"));
    if (c.has("maps")) card.network.heads = parseHeads(c.text("maps"));
  } catch (const Error& e) {
    throw Error(c.origin() + ": " + e.what());
  }
  card.network.bins = c.integer("bins", card.network.bins);
  card.network.unet_width = c.integer("unet_width", card.network.unet_width);
  card.input_size = c.integer("size", card.input_size);
  card.input_crop = c.integer("crop", card.input_crop);
  card.input_extent = c.number("extent", card.input_extent);
  v.group = c.text("group", v.group);
  o.schedule.epochs = c.integer("epochs", o.schedule.epochs);
  o.batch = c.integer("batch", o.batch);
  o.schedule.initial_rate = c.number("lr", o.schedule.initial_rate);
  if (c.has("schedule")) o.schedule.kind = parseSchedule(c.text("schedule"));
  if (c.has("split")) {
    const std::vector<double> split = c.numbers("split", 2);
    o.split.train = split[0];
    o.split.val = split[1];
  }
  o.split.val_is_test = c.flag("val_is_test", o.split.val_is_test);
  o.max_train_images = c.integer("max_train_images", o.max_train_images);
  o.max_val_images = c.integer("max_val_images", o.max_val_images);
  o.threads = c.integer("threads", o.threads);
  o.seed = std::uint64_t(c.integer("seed", int(o.seed)));
  card.loss.regression = c.flag("regression", card.loss.regression);
  card.loss.orientation = c.flag("orientation", card.loss.orientation);
  card.loss.graspability = c.flag("graspability", card.loss.graspability);
  card.loss.attention = c.flag("attention", card.loss.attention);
  card.loss.masked_geometry = c.flag("masked_geometry", card.loss.masked_geometry);
  card.soft_quality = c.flag("soft_quality", card.soft_quality);
  for (const std::string key : {"jaw", "precision", "depth"}) {
    if (!c.has(key)) continue;
    try {
      if (key == "jaw")
        card.jaw = grasp::parseJawChoice(c.text(key));
      else if (key == "depth")
        card.input_depth = grasp::parseDepthSource(c.text(key));
      else
        o.precision = parsePrecision(c.text(key));
    } catch (const Error& e) {
      throw Error(c.where(key) + ": " + e.what());
    }
  }
  if (c.has("paper_iou_25")) v.paper_25 = c.number("paper_iou_25");
  if (c.has("paper_iou_30")) v.paper_30 = c.number("paper_iou_30");
}

nlohmann::json optionalJson(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json();
}

nlohmann::json toJson(const AblationRow& r) {
  return {{"variant", r.name},
          {"group", r.group},
          {"test_iou_0.25", r.test_accuracy[0]},
          {"test_iou_0.30", r.test_accuracy[1]},
          {"test_iou_0.50", r.test_accuracy[2]},
          {"test_images", r.test_images},
          {"best_epoch", r.best_epoch},
          {"best_val_loss", r.best_val_loss},
          {"paper_iou_0.25", optionalJson(r.paper_25)},
          {"paper_iou_0.30", optionalJson(r.paper_30)}};
}

// Rows already in OUT/results.jsonl, by variant name.
std::map<std::string, AblationRow> finishedRows(const std::string& path) {
  std::map<std::string, AblationRow> rows;
  std::ifstream in(path);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      AblationRow r;
      r.name = j.at("variant").get<std::string>();
      r.group = j.value("group", r.name);
      r.test_accuracy = {j.at("test_iou_0.25").get<double>(), j.at("test_iou_0.30").get<double>(),
                         j.at("test_iou_0.50").get<double>()};
      r.test_images = j.at("test_images").get<int>();
      r.best_epoch = j.at("best_epoch").get<int>();
      r.best_val_loss = j.at("best_val_loss").get<double>();
      rows[r.name] = r;
    } catch (const nlohmann::json::exception& e) {
      throw Error(fmt::format("{}:{}: not a result line ({})", path, line_number, e.what()));
    }
  }
  return rows;
}

AblationRow runVariant(const AblationVariant& v, bool progress) {
  TrainOptions o = v.train;
  o.progress = progress;
  const TrainingState state = trainingState(o.out, o.schedule.epochs);
  if (state != TrainingState::kFinished) {
    o.resume = state == TrainingState::kUnfinished;
    log().info("ablation: {} {}", o.resume ? "resuming" : "training", v.name);
    train(o);
  }
  const Model model = Model::load(o.out);
  grasp::Dataset dataset = grasp::Dataset::open(o.dataset);
  dataset.useDepth(model.card().input_depth);  // scored on the depth it was trained on
  const std::vector<int> test = grasp::splitByObject(dataset, o.split).test;
  EvaluateOptions eval;
  eval.threads = o.threads;
  eval.progress = progress;
  const ModelEvaluation e = evaluateModel(model, dataset, test, eval);
  AblationRow r;
  r.name = v.name;
  r.group = v.group;
  for (std::size_t i = 0; i < 3; ++i) r.test_accuracy[i] = e.accuracy.fraction(i);
  r.test_images = int(e.accuracy.images);
  r.best_epoch = model.card().scores.value("epoch", -1);
  r.best_val_loss = model.card().scores.value("val_loss", 0.0);
  return r;
}

}  // namespace

AblationPlan loadAblationPlan(const std::string& path) {
  const Config c = Config::load(path);
  c.allowOnly({"dataset", "out", "paper_note", "sgt_images", "base", "variants"});
  AblationPlan plan;
  plan.dataset = c.text("dataset");
  plan.out = c.text("out");
  plan.paper_note = c.text("paper_note", "");
  plan.sgt_images = c.integer("sgt_images", 0);
  if (plan.sgt_images < 0) throw Error(c.where("sgt_images") + ": must be 0 or more");
  const Config base = c.section("base");
  const Config variants = c.section("variants");
  if (variants.keys().empty()) throw Error(path + ": no variants");
  for (const std::string& name : variants.keys()) {
    AblationVariant v;
    v.name = name;
    v.group = name;
    v.train.dataset = plan.dataset;
    v.train.out = (fs::path(plan.out) / name).string();
    applyKeys(base, v);
    applyKeys(variants.section(name), v);
    v.train.card.width_scale = 150.0 * v.train.card.input_size / 320;
    plan.variants.push_back(v);
  }
  return plan;
}

std::vector<AblationRow> runAblation(const AblationPlan& plan, bool progress) {
  fs::create_directories(plan.out);
  const std::string results = plan.out + "/results.jsonl";
  std::map<std::string, AblationRow> done = finishedRows(results);
  std::vector<AblationRow> rows;
  for (const AblationVariant& v : plan.variants) {
    AblationRow r;
    if (auto it = done.find(v.name); it != done.end()) {
      r = it->second;
      r.group = v.group;  // the plan's, also for lines written before
      log().info("ablation: {} done already ({})", v.name, results);
    } else {
      r = runVariant(v, progress);
      r.paper_25 = v.paper_25;
      r.paper_30 = v.paper_30;
      std::ofstream(results, std::ios::app) << toJson(r).dump() << "\n";
    }
    r.paper_25 = v.paper_25;  // the plan's figures, also for lines written before
    r.paper_30 = v.paper_30;
    rows.push_back(r);
  }
  return rows;
}

namespace {

std::string percent(const std::optional<double>& x) {
  return x ? fmt::format("{:.2f}", 100 * *x) : std::string("–");
}

// Mean and sample standard deviation, in percent.
std::string meanAndSpread(const std::vector<double>& x) {
  if (x.empty()) return "–";
  double mean = 0, square = 0;
  for (double v : x) mean += v / double(x.size());
  for (double v : x) square += (v - mean) * (v - mean);
  const double sd = x.size() > 1 ? std::sqrt(square / double(x.size() - 1)) : 0.0;
  return fmt::format("{:.2f} ± {:.2f}", 100 * mean, 100 * sd);
}

// One line per group of more than one variant: its seeds' mean and spread.
std::string groupLines(const std::vector<AblationRow>& rows) {
  std::map<std::string, std::vector<const AblationRow*>> groups;
  std::vector<std::string> order;
  for (const AblationRow& r : rows) {
    if (groups[r.group].empty()) order.push_back(r.group);
    groups[r.group].push_back(&r);
  }
  std::string t;
  for (const std::string& g : order) {
    const auto& members = groups[g];
    if (members.size() < 2) continue;
    std::vector<double> iou, sgt;
    for (const AblationRow* r : members) {
      iou.push_back(r->test_accuracy[0]);
      if (r->sgt) sgt.push_back(*r->sgt);
    }
    t += fmt::format("| {} | {} | {} | {} |\n", g, members.size(), meanAndSpread(iou),
                     meanAndSpread(sgt));
  }
  return t.empty() ? t
                   : "\nOver seeds (mean ± standard deviation):\n\n| group | variants | IoU 0.25 "
                     "(%) | SGT (%) |\n| --- | --- | --- | --- |\n" +
                         t;
}

}  // namespace

std::string ablationTable(const AblationPlan& plan, const std::vector<AblationRow>& rows,
                          std::optional<double> sgt_oracle,
                          std::optional<double> sgt_oracle_moved) {
  auto paper = [](const std::optional<double>& x) {
    return x ? fmt::format("{:.2f}", *x) : std::string("–");
  };
  const bool sgt = plan.sgt_images > 0;
  std::string t = fmt::format(
      "Ablation on {} (test split, best grasp per image){}\n\n"
      "| variant | IoU 0.25 (%) | IoU 0.30 (%) | IoU 0.50 (%) | test images | best epoch | "
      "paper IoU 0.25 | paper IoU 0.30 |{}\n| --- | --- | --- | --- | --- | --- | --- | --- |{}\n",
      plan.dataset, plan.paper_note.empty() ? "" : "; " + plan.paper_note,
      sgt ? fmt::format(" SGT (%, {} images) |", plan.sgt_images) : "", sgt ? " --- |" : "");
  for (const AblationRow& r : rows) {
    t += fmt::format("| {} | {:.2f} | {:.2f} | {:.2f} | {} | {} | {} | {} |{}\n", r.name,
                     100 * r.test_accuracy[0], 100 * r.test_accuracy[1], 100 * r.test_accuracy[2],
                     r.test_images, r.best_epoch + 1, paper(r.paper_25), paper(r.paper_30),
                     sgt ? " " + percent(r.sgt) + " |" : "");
  }
  if (sgt && sgt_oracle)
    t += fmt::format(
        "\nThe annotations' first grasp (the SGT's oracle): {} % replayed as annotated{}.\n",
        percent(sgt_oracle),
        sgt_oracle_moved ? fmt::format(", {} % moved 10 um (the fair ceiling: the "
                                       "replay repeats the trial that made the label)",
                                       percent(sgt_oracle_moved))
                         : "");
  return t + groupLines(rows);
}

}  // namespace orangesim::orange
