// orange: the learning-rate schedules of ORANGE.md "Training", as a small state machine the
// trainer asks after each epoch's validation. Plain C++, so the rules are tested on their own.
//  - plateau (the reference code; the default): when the validation loss has not improved for
//    `patience` epochs, cut the rate by `factor` and go back to the best weights; stop at the
//    `max_cuts`-th cut or after the last epoch;
//  - exponential (the paper): rate = initial * decay^epoch; stop early when the validation loss
//    has not improved for `patience` epochs.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace orangesim::orange {

enum class ScheduleKind { kPlateau, kExponential };
std::string toString(ScheduleKind kind);              // "plateau", "exponential"
ScheduleKind parseSchedule(const std::string& name);  // throws Error naming the choices

struct ScheduleOptions {
  ScheduleKind kind = ScheduleKind::kPlateau;
  double initial_rate = 0.002;  // Adam's learning rate (ORANGE.md)
  int epochs = 50;              // at most
  double factor = 0.3;          // plateau: each cut multiplies the rate by this
  int plateau_patience = 2;     // plateau: epochs without improvement before a cut
  int max_cuts = 4;             // plateau: the run stops at this cut
  double decay = 0.95;          // exponential: per epoch (the paper gives no figure)
  int early_stop_patience = 5;  // exponential: epochs without improvement before stopping
};

class Schedule {
 public:
  enum class Action {
    kContinue,
    kCutAndRestore,  // the caller restores the best weights and continues at rate()
    kStop,
  };

  explicit Schedule(const ScheduleOptions& options);

  // After epoch `epoch` (0-based) with this validation loss. NaN never counts as better.
  Action onEpochEnd(int epoch, double val_loss);
  // The rate for the next epoch.
  double rate() const { return rate_; }
  bool lastWasBest() const { return last_was_best_; }
  double bestLoss() const { return best_loss_; }
  int bestEpoch() const { return best_epoch_; }
  const std::string& stopReason() const { return stop_reason_; }

  // For checkpoints: the state after the last onEpochEnd.
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);

 private:
  ScheduleOptions options_;
  double rate_;
  double best_loss_;
  int best_epoch_ = -1;
  int stale_epochs_ = 0;
  int cuts_ = 0;
  bool last_was_best_ = false;
  std::string stop_reason_;
};

}  // namespace orangesim::orange
