#include "orange/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "grasp/dataset.h"
#include "grasp/maps.h"
#include "grasp/metric.h"
#include "orange/detail_batches.h"
#include "orange/detail_decode.h"
#include "orange/detail_loss.h"
#include "orange/detail_model.h"
#include "orange/detail_tensors.h"
#include "orange/preprocess.h"

namespace orangesim::orange {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using internal::Batch;
using internal::ImageCache;
using internal::makeBatch;
using internal::spread;

internal::LossTerms lossOf(const ModelCard& card, const internal::HeadOutputs& out,
                           const internal::Targets& t) {
  return card.network.heads == Heads::kOrange ? internal::orangeLoss(out, t, card.loss)
                                              : internal::ggcnnLoss(out, t, card.loss);
}

nlohmann::json toJson(const EpochRecord& r) {
  auto finite = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  return {{"epoch", r.epoch},
          {"rate", r.rate},
          {"train_loss", finite(r.train_loss)},
          {"train_terms",
           {{"regression", r.train_regression},
            {"orientation", r.train_orientation},
            {"graspability", r.train_graspability},
            {"attention", r.train_attention}}},
          {"val_loss", finite(r.val_loss)},
          {"val_iou_0.25", r.val_accuracy[0]},
          {"val_iou_0.30", r.val_accuracy[1]},
          {"val_iou_0.50", r.val_accuracy[2]},
          {"images_per_second", r.images_per_second},
          {"seconds", r.seconds},
          {"best", r.best},
          {"action", r.action}};
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  writeFileAtomically(path, j.dump(2) + "\n");
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
}

void checkOutputFolder(const TrainOptions& o) {
  if (o.out.empty()) throw Error("train: no output folder (--out)");
  const std::string checkpoint = o.out + "/checkpoint/state.json";
  if (o.resume) {
    if (!fs::exists(checkpoint))
      throw Error(o.out + ": nothing to resume (no checkpoint/state.json)");
  } else if (fs::exists(o.out + "/card.json") || fs::exists(checkpoint)) {
    throw Error(o.out +
                " already holds a model; pass --resume to continue its training or choose "
                "another --out");
  }
}

// The threads and the seed are set before the network draws its initial weights.
Model seededModel(const TrainOptions& o) {
  if (o.threads > 0) torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  return Model(o.card);
}

class Trainer {
 public:
  explicit Trainer(const TrainOptions& o)
      : o_(o),
        // The set, reading the depth the model trains on.
        dataset_(std::move(grasp::Dataset::open(o.dataset).useDepth(o.card.input_depth))),
        split_(grasp::splitByObject(dataset_, o.split)),
        train_(spread(split_.train, o.max_train_images)),
        val_(spread(split_.val, o.max_val_images)),
        schedule_(o.schedule),
        model_(seededModel(o)),
        cache_(dataset_, o.card.input_size, o.card.input_crop, o.card.input_extent,
               std::size_t(4) << 30),
        builder_(o.card.mapOptions()) {
    if (o.batch < 1) throw Error("train: the batch size must be at least 1");
    if (o.resume) {
      resumeFromCheckpoint();
    } else {
      if (!o.init_from.empty()) {
        model_.loadWeights(o.init_from);
        model_.card().options["init_from"] = o.init_from;
      }
      describeTraining();
    }
    // NHWC trains faster than NCHW, in bf16 much faster (docs/RESULTS.md); the weights are saved
    // NCHW all the same.
    model_.impl().network->useChannelsLast();
    adam_ = std::make_unique<torch::optim::Adam>(model_.impl().network->parameters(),
                                                 torch::optim::AdamOptions(schedule_.rate()));
    if (o.resume) {
      torch::serialize::InputArchive archive;
      archive.load_from(checkpointDir() + "/optimizer.pt");
      adam_->load(archive);
      setRate(schedule_.rate());
    }
  }

  TrainSummary run() {
    TrainSummary summary;
    summary.train_images = int(train_.size());
    summary.val_images = int(val_.size());
    summary.test_images = int(split_.test.size());
    log().info("training {} on {}: {} training images, {} validation, {} test ({} objects)",
               describeNetwork(), o_.dataset, train_.size(), val_.size(), split_.test.size(),
               split_.objects);
    std::error_code ec;
    fs::create_directories(o_.out, ec);
    if (ec) throw Error(o_.out + ": cannot create the model folder: " + ec.message());
    std::ofstream jsonl(o_.out + "/train_log.jsonl", std::ios::app);
    if (!jsonl) throw Error(o_.out + "/train_log.jsonl: cannot write");
    for (int epoch = first_epoch_; epoch < o_.schedule.epochs; ++epoch) {
      const EpochRecord r = runEpoch(epoch);
      jsonl << toJson(r).dump() << "\n" << std::flush;
      ++summary.epochs_run;
      summary.last_epoch = epoch;
      if (r.action == "stop") break;
    }
    summary.best_epoch = schedule_.bestEpoch();
    summary.best_val_loss = schedule_.bestLoss();
    summary.best_val_accuracy = best_accuracy_;
    summary.stop_reason = schedule_.stopReason();
    return summary;
  }

 private:
  std::string checkpointDir() const { return o_.out + "/checkpoint"; }

  std::string describeNetwork() const {
    const ModelCard& c = model_.card();
    return fmt::format(
        "{} with {} maps{} at {} px{} ({} parameters)", toString(c.network.backbone),
        toString(c.network.heads),
        c.network.heads == Heads::kOrange ? fmt::format(", N = {}", c.network.bins) : "",
        c.input_size,
        c.input_extent > 0 ? fmt::format(" from the centred {:.3f} m of each image", c.input_extent)
        : c.input_crop > 0 ? fmt::format(" from the centred {} px of each image", c.input_crop)
                           : "",
        model_.parameterCount());
  }

  void describeTraining() {
    ModelCard& c = model_.card();
    c.training_data = fmt::format("{} (object-wise split{}: {} train / {} val / {} test images)",
                                  internal::datasetDescription(o_.dataset),
                                  o_.split.val_is_test ? ", validated on test" : "", train_.size(),
                                  val_.size(), split_.test.size());
    c.options["split"] = {
        {"train", o_.split.train}, {"val", o_.split.val}, {"val_is_test", o_.split.val_is_test}};
    c.options["schedule"] = toString(o_.schedule.kind);
    c.options["learning_rate"] = o_.schedule.initial_rate;
    c.options["batch"] = o_.batch;
    c.options["epochs"] = o_.schedule.epochs;
    c.options["seed"] = o_.seed;
    c.options["precision"] = toString(o_.precision);
  }

  void resumeFromCheckpoint() {
    const nlohmann::json state = readJsonFile(checkpointDir() + "/state.json");
    model_ = Model::load(checkpointDir());
    const std::string precision =
        model_.card().options.value("precision", toString(Precision::kFloat32));
    if (precision != toString(o_.precision))
      throw Error(fmt::format("{}: its training ran in {}; resume it with --precision {}", o_.out,
                              precision, precision));
    try {
      first_epoch_ = state.at("epoch").get<int>() + 1;
      if (state.value("stopped", false)) {
        throw Error(o_.out + ": its training already ended (" +
                    state.at("schedule").value("stop_reason", std::string("stopped")) +
                    "); train a new model to go on");
      }
      if (first_epoch_ >= o_.schedule.epochs) {
        throw Error(fmt::format("{}: it has trained {} epochs already; ask for more (--epochs)",
                                o_.out, first_epoch_));
      }
      schedule_.restore(state.at("schedule"));
      if (state.contains("best_accuracy"))
        best_accuracy_ = state.at("best_accuracy").get<std::array<double, 3>>();
    } catch (const nlohmann::json::exception& e) {
      throw Error(checkpointDir() + "/state.json: " + e.what());
    }
    log().info("resuming {} at epoch {} (rate {:.2g})", o_.out, first_epoch_ + 1, schedule_.rate());
  }

  void setRate(double rate) {
    for (auto& group : adam_->param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate);
  }

  // One pass over the training images in the epoch's order; fills r's training figures.
  void trainPass(int epoch, EpochRecord& r) {
    const auto start = Clock::now();
    // The order of epoch e depends only on the seed and e, so a resumed run draws the same.
    std::vector<int> order = train_;
    std::mt19937_64 rng(o_.seed * 1000003u + std::uint64_t(epoch));
    std::shuffle(order.begin(), order.end(), rng);

    auto& net = *model_.impl().network;
    net.train();
    std::optional<ProgressBar> bar;
    if (o_.progress)
      bar.emplace(order.size(), fmt::format("epoch {}/{}", epoch + 1, o_.schedule.epochs), "img");
    double loss_sum = 0, terms[4] = {0, 0, 0, 0};
    for (std::size_t begin = 0; begin < order.size(); begin += std::size_t(o_.batch)) {
      const std::size_t end = std::min(order.size(), begin + std::size_t(o_.batch));
      const Batch b = makeBatch(cache_, builder_, model_.card(), order, begin, end);
      adam_->zero_grad();
      const internal::LossTerms loss =
          lossOf(model_.card(), internal::forwardIn(net, b.depth, o_.precision), b.targets);
      const double value = loss.total.item<double>();
      if (!std::isfinite(value)) {
        throw Error(fmt::format(
            "train: the loss became {} at epoch {}, image {} of {}; the last good epoch is in "
            "{} (lower the learning rate?)",
            value, epoch + 1, begin + 1, order.size(), checkpointDir()));
      }
      loss.total.backward();
      adam_->step();
      const double n = double(end - begin);
      loss_sum += value * n;
      terms[0] += loss.regression * n;
      terms[1] += loss.orientation * n;
      terms[2] += loss.graspability * n;
      terms[3] += loss.attention * n;
      if (bar) {
        bar->setStatus(fmt::format("loss {:.4f}", loss_sum / double(end)));
        bar->advance(end - begin);
      }
    }
    const double train_seconds = secondsSince(start);
    if (bar) bar->finish();
    const double images = double(order.size());
    r.train_loss = loss_sum / images;
    r.train_regression = terms[0] / images;
    r.train_orientation = terms[1] / images;
    r.train_graspability = terms[2] / images;
    r.train_attention = terms[3] / images;
    r.images_per_second = images / train_seconds;
  }

  // The schedule's verdict on the epoch: the best weights saved, the rate cut (back to the best
  // weights) or kept.
  Schedule::Action applySchedule(int epoch, EpochRecord& r) {
    const Schedule::Action action = schedule_.onEpochEnd(epoch, r.val_loss);
    r.best = schedule_.lastWasBest();
    if (r.best) {
      best_accuracy_ = r.val_accuracy;
      ModelCard& c = model_.card();
      c.scores = {{"epoch", epoch},
                  {"val_loss", r.val_loss},
                  {"val_iou_0.25", r.val_accuracy[0]},
                  {"val_iou_0.30", r.val_accuracy[1]},
                  {"val_iou_0.50", r.val_accuracy[2]}};
      model_.save(o_.out);
    }
    r.action = action == Schedule::Action::kStop            ? "stop"
               : action == Schedule::Action::kCutAndRestore ? "cut and restore"
                                                            : "continue";
    if (action == Schedule::Action::kCutAndRestore) {
      // Back to the best weights, with fresh Adam moments at the lower rate.
      model_.loadWeights(o_.out);
      adam_ = std::make_unique<torch::optim::Adam>(model_.impl().network->parameters(),
                                                   torch::optim::AdamOptions(schedule_.rate()));
    } else {
      setRate(schedule_.rate());
    }
    return action;
  }

  EpochRecord runEpoch(int epoch) {
    const auto start = Clock::now();
    EpochRecord r;
    r.epoch = epoch;
    r.rate = schedule_.rate();
    trainPass(epoch, r);
    validate(r);
    const Schedule::Action action = applySchedule(epoch, r);
    r.seconds = secondsSince(start);
    // A run stopped by its schedule is over; one that used up its epochs may be given more.
    writeCheckpoint(epoch, action == Schedule::Action::kStop && epoch + 1 < o_.schedule.epochs);
    log().info(
        "epoch {}: train loss {:.4f}, val loss {:.4f}, val IoU>0.25 {:.1f} % ({:.1f} img/s, {}){}",
        epoch + 1, r.train_loss, r.val_loss, 100 * r.val_accuracy[0], r.images_per_second,
        formatDuration(r.seconds), r.best ? ", best so far" : "");
    if (action == Schedule::Action::kCutAndRestore)
      log().info("validation loss stalled: back to epoch {}, rate {:.2g}",
                 schedule_.bestEpoch() + 1, schedule_.rate());
    return r;
  }

  // The validation loss and the accuracy of each validation image's best grasp.
  void validate(EpochRecord& r) {
    auto& net = *model_.impl().network;
    net.eval();
    torch::NoGradGuard no_grad;
    grasp::Accuracy accuracy;
    double loss_sum = 0;
    for (std::size_t begin = 0; begin < val_.size(); begin += std::size_t(o_.batch)) {
      const std::size_t end = std::min(val_.size(), begin + std::size_t(o_.batch));
      const Batch b = makeBatch(cache_, builder_, model_.card(), val_, begin, end);
      const internal::HeadOutputs out = internal::forwardIn(net, b.depth, o_.precision);
      loss_sum += lossOf(model_.card(), out, b.targets).total.item<double>() * double(end - begin);
      for (std::size_t i = 0; i < end - begin; ++i) {
        if (b.grasps[i].empty()) continue;  // nothing to score against (evaluate.h)
        const internal::DecodedOutputs d = internal::decodeOutputs(model_.card(), out, int(i));
        double iou = 0;
        if (d.best) iou = grasp::bestMatch(b.views[i].toImage(d.best->rect), b.grasps[i]).best_iou;
        accuracy.add(iou);
      }
    }
    r.val_loss = val_.empty() ? 0 : loss_sum / double(val_.size());
    for (std::size_t i = 0; i < 3; ++i) r.val_accuracy[i] = accuracy.fraction(i);
  }

  void writeCheckpoint(int epoch, bool stopped) {
    const std::string dir = checkpointDir();
    model_.save(dir);
    torch::serialize::OutputArchive archive;
    adam_->save(archive);
    archive.save_to(dir + "/optimizer.pt.tmp");
    moveIntoPlace(dir + "/optimizer.pt.tmp", dir + "/optimizer.pt");
    writeJsonFile(dir + "/state.json", {{"epoch", epoch},
                                        {"stopped", stopped},
                                        {"schedule", schedule_.state()},
                                        {"best_accuracy", best_accuracy_}});
  }

  TrainOptions o_;
  grasp::Dataset dataset_;
  grasp::DatasetSplit split_;
  std::vector<int> train_, val_;
  Schedule schedule_;
  Model model_;
  ImageCache cache_;
  grasp::MapBuilder builder_;
  std::unique_ptr<torch::optim::Adam> adam_;
  int first_epoch_ = 0;
  std::array<double, 3> best_accuracy_{};
};

}  // namespace

TrainingState trainingState(const std::string& out, int epochs) {
  const std::string path = out + "/checkpoint/state.json";
  if (!fs::exists(path)) return TrainingState::kNone;
  const nlohmann::json state = readJsonFile(path);
  const bool over = state.value("stopped", false) || state.value("epoch", 0) + 1 >= epochs;
  return over ? TrainingState::kFinished : TrainingState::kUnfinished;
}

TrainSummary train(const TrainOptions& options) {
  checkOutputFolder(options);
  Trainer trainer(options);
  return trainer.run();
}

}  // namespace orangesim::orange
