// orange: training a model on a Jacquard- or Cornell-format dataset (ORANGE.md "Training"):
// an object-wise split, Adam at 0.002 in batches of 8, the plateau or exponential schedule with
// early stopping, a checkpoint after every epoch (resumable), a progress bar and one JSONL line
// per epoch. The best model (lowest validation loss) is kept in the output folder.
//
// Output folder:  card.json, model.pt           the best model so far
//                 train_log.jsonl               one line per epoch
//                 checkpoint/                   the latest epoch: model, optimizer, trainer state
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "grasp/split.h"
#include "orange/model.h"
#include "orange/precision.h"
#include "orange/schedule.h"

namespace orangesim::orange {

struct TrainOptions {
  std::string dataset;  // folder
  std::string out;      // model folder; must not hold a model unless resuming
  ModelCard card;       // network, input size, maps and loss switches
  ScheduleOptions schedule;
  int batch = 8;
  grasp::SplitOptions split;
  int threads = 0;  // torch intra-op threads; 0 keeps torch's default
  // The forward and backward passes' arithmetic (the weights and Adam stay float). bf16 is about
  // 1.5x faster on a CPU with AVX512-BF16 (docs/RESULTS.md); FP32 gives the same numbers on any
  // CPU.
  Precision precision = Precision::kFloat32;
  std::uint64_t seed = 1;
  std::string init_from;  // a model folder to warm-start from
  bool resume = false;    // continue from out/checkpoint
  // 0 = all; otherwise that many images, evenly spread over the part (quick runs and tests).
  int max_train_images = 0;
  int max_val_images = 0;
  bool progress = true;  // progress bar on a terminal
};

struct EpochRecord {
  int epoch = 0;  // 0-based
  double rate = 0;
  double train_loss = 0;
  double train_regression = 0, train_orientation = 0, train_graspability = 0, train_attention = 0;
  double val_loss = 0;
  // IoU 0.25 / 0.30 / 0.50 of the best grasp per image, over the images with annotations
  std::array<double, 3> val_accuracy{};
  double images_per_second = 0;  // training images
  double seconds = 0;            // the whole epoch, validation included
  bool best = false;
  std::string action;  // "continue", "cut and restore", "stop"
};

struct TrainSummary {
  int epochs_run = 0;  // in this call (a resumed run counts only its own)
  int last_epoch = -1;
  int best_epoch = -1;
  double best_val_loss = 0;
  std::array<double, 3> best_val_accuracy{};
  std::string stop_reason;
  int train_images = 0, val_images = 0, test_images = 0;
};

// What an output folder holds: nothing yet, a training that can go on (--resume), or one that is
// over (its schedule stopped it, or it has had `epochs` epochs).
enum class TrainingState { kNone, kUnfinished, kFinished };
TrainingState trainingState(const std::string& out, int epochs);

// Throws orangesim::Error for a bad dataset, split, output folder or checkpoint, and when the
// loss becomes NaN (the weights of the last good epoch are kept on disk).
TrainSummary train(const TrainOptions& options);

}  // namespace orangesim::orange
