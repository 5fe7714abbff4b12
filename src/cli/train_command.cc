// cli: `orangesim train` — trains an ORANGE (or GG-CNN baseline) model on a dataset
// (orange/trainer.h): object-wise split, Adam, plateau or exponential schedule, a checkpoint per
// epoch and --resume.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "core/error.h"
#include "orange/trainer.h"

namespace orangesim::cli {
namespace {

struct TrainArgs {
  orange::TrainOptions o;
  std::string backbone = "ggcnn2", maps = "orange", schedule = "plateau", precision = "fp32",
              depth = "perfect";
  double width_scale = 0;  // 0: 150 px at S = 320, scaled to S (ORANGE.md)
  std::vector<double> split{0.8, 0.1};
  bool no_regression = false, no_orientation = false, no_graspability = false, no_attention = false,
       masked_geometry = false, binary_q = false, max_jaw = false, no_progress = false;
};

void runTrain(TrainArgs& a) {
  orange::TrainOptions& o = a.o;
  o.card.network.backbone = orange::parseBackbone(a.backbone);
  o.card.network.heads = orange::parseHeads(a.maps);
  o.card.input_depth = grasp::parseDepthSource(a.depth);
  o.card.width_scale = a.width_scale > 0 ? a.width_scale : 150.0 * o.card.input_size / 320;
  o.card.soft_quality = !a.binary_q;
  o.card.jaw = a.max_jaw ? grasp::JawChoice::kLargest : grasp::JawChoice::kSmallest;
  o.card.loss = {!a.no_regression, !a.no_orientation, !a.no_graspability, !a.no_attention,
                 a.masked_geometry};
  if (o.card.network.heads == orange::Heads::kGgCnn &&
      (a.no_orientation || a.no_graspability || a.no_attention)) {
    throw Error(
        "train: --no-orientation, --no-graspability and --no-attention are ORANGE "
        "loss terms; GG-CNN maps have only the regression");
  }
  o.schedule.kind = orange::parseSchedule(a.schedule);
  o.precision = orange::parsePrecision(a.precision);
  if (a.split.size() != 2) throw Error("train: --split takes TRAIN,VAL fractions");
  o.split.train = a.split[0];
  o.split.val = a.split[1];
  o.progress = !a.no_progress;
  const orange::TrainSummary s = orange::train(o);
  std::cout << fmt::format(
      "{}: {} epochs run ({}); best epoch {} with validation loss {:.4f}, IoU>0.25 {:.1f} %, "
      "IoU>0.30 {:.1f} %\n"
      "test with: orangesim eval --dataset {} --model {}\n",
      o.out, s.epochs_run, s.stop_reason, s.best_epoch + 1, s.best_val_loss,
      100 * s.best_val_accuracy[0], 100 * s.best_val_accuracy[1], o.dataset, o.out);
}

// The model's network, input and decoding.
void addNetworkOptions(CLI::App* sub, TrainArgs& a) {
  orange::TrainOptions& o = a.o;
  sub->add_option("--backbone", a.backbone, "ggcnn2 or unet")
      ->check(CLI::IsMember({"ggcnn2", "unet"}))
      ->capture_default_str();
  sub->add_option("--maps", a.maps, "orange (per-bin maps) or ggcnn (the baseline's)")
      ->check(CLI::IsMember({"orange", "ggcnn"}))
      ->capture_default_str();
  sub->add_option("--bins", o.card.network.bins, "orientation bins N")
      ->check(CLI::Range(1, 36))
      ->capture_default_str();
  sub->add_option("--unet-width", o.card.network.unet_width, "U-Net base width (paper: 64)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--size", o.card.input_size, "network input size S in pixels")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--crop", o.card.input_crop,
                  "train on the centred square of this many image pixels, resized to S (0: the "
                  "whole shorter side); the model keeps it for inference")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--extent", o.card.input_extent,
                  "crop by metres instead: the centred square this many metres wide at the depth "
                  "of the image's middle, from each image's focal length (its scene file or the "
                  "set's camera.json), so that the model sees one scale through any camera; 0: "
                  "--crop pixels")
      ->check(CLI::Range(0.0, 5.0))
      ->capture_default_str();
  sub->add_option("--depth", a.depth,
                  "the images' depth to train on: perfect (_perfect_depth.tiff) or stereo (the "
                  "sensor's, _stereo_depth.tiff); the card keeps it for eval and sgt")
      ->check(CLI::IsMember({"perfect", "stereo"}))
      ->capture_default_str();
  sub->add_option("--width-scale", a.width_scale,
                  "map pixels that W = 1 stands for (default: 150 at S = 320, scaled to S)");
  sub->add_option("--decode-sigma", o.card.decode_sigma,
                  "ORANGE maps: the card's decoding filter, GG-CNN's Gaussian on each bin before "
                  "the argmax, in pixels (0: the paper's raw argmax)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

// The schedule, the data and the split.
void addScheduleOptions(CLI::App* sub, TrainArgs& a) {
  orange::TrainOptions& o = a.o;
  sub->add_option("--epochs", o.schedule.epochs, "at most this many epochs")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--batch", o.batch, "images per step")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--lr", o.schedule.initial_rate, "Adam's learning rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--schedule", a.schedule,
                  "plateau (the reference code: x0.3 after 2 stale epochs, back to the best, "
                  "stop at the 4th cut) or exponential (the paper: decay per epoch, early stop)")
      ->check(CLI::IsMember({"plateau", "exponential"}))
      ->capture_default_str();
  sub->add_option("--decay", o.schedule.decay, "exponential: rate factor per epoch")
      ->capture_default_str();
  sub->add_option("--patience", o.schedule.early_stop_patience,
                  "exponential: stop after this many epochs without a better validation loss")
      ->capture_default_str();
  sub->add_option("--split", a.split,
                  "TRAIN,VAL fractions of the objects (the rest is the test set)")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  sub->add_flag("--val-is-test", o.split.val_is_test,
                "the reference code's split: validate on the test set (train on TRAIN+VAL)");
  sub->add_option("--max-train-images", o.max_train_images,
                  "use only this many training images, spread over the split (0: all)");
  sub->add_option("--max-val-images", o.max_val_images, "the same for validation (0: all)");
  sub->add_option("--threads", o.threads, "torch threads (0: torch's default, all cores)");
  sub->add_option("--seed", o.seed, "initial weights and image order")->capture_default_str();
}

}  // namespace

void addTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  orange::TrainOptions& o = args->o;
  CLI::App* sub = app.add_subcommand("train", "Train an ORANGE or GG-CNN model on a dataset");
  sub->add_option("--dataset", o.dataset, "dataset folder (Jacquard or Cornell layout)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", o.out, "model folder (card.json, model.pt, train_log.jsonl)")
      ->required();
  addNetworkOptions(sub, *args);
  addScheduleOptions(sub, *args);
  sub->add_option("--precision", args->precision,
                  "fp32, or bf16 (about 1.5x faster where the CPU has AVX512-BF16; the weights "
                  "and Adam stay fp32)")
      ->check(CLI::IsMember({"fp32", "bf16"}))
      ->capture_default_str();
  sub->add_option("--init-from", o.init_from, "start from this model's weights")
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--resume", o.resume, "continue the training in --out from its checkpoint");
  sub->add_flag("--no-regression", args->no_regression, "ablation: drop the MSE of Q, cos, sin, W");
  sub->add_flag("--no-orientation", args->no_orientation,
                "ablation: drop the bin classification (BCE of O)");
  sub->add_flag("--no-graspability", args->no_graspability, "ablation: drop the BCE of Gamma");
  sub->add_flag("--no-attention", args->no_attention,
                "ablation: drop the orientation attention (MSE of Q * sigma(O))");
  sub->add_flag("--masked-geometry", args->masked_geometry,
                "not in the paper: score cos, sin and W on grasp pixels only (for sparsely "
                "annotated sets such as the simulated ones)");
  sub->add_flag("--binary-q", args->binary_q, "ablation: binary Q instead of the soft one");
  sub->add_flag("--max-jaw", args->max_jaw,
                "ablation: draw the largest jaw instead of the smallest");
  sub->add_flag("--no-progress", args->no_progress, "no progress bar");
  sub->callback([args] { runTrain(*args); });
}

}  // namespace orangesim::cli
