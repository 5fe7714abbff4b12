#include "orange/schedule.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim::orange {

std::string toString(ScheduleKind kind) {
  return kind == ScheduleKind::kPlateau ? "plateau" : "exponential";
}

ScheduleKind parseSchedule(const std::string& name) {
  if (name == "plateau") return ScheduleKind::kPlateau;
  if (name == "exponential") return ScheduleKind::kExponential;
  throw Error("unknown schedule '" + name + "' (use plateau or exponential)");
}

Schedule::Schedule(const ScheduleOptions& options)
    : options_(options),
      rate_(options.initial_rate),
      best_loss_(std::numeric_limits<double>::infinity()) {}

Schedule::Action Schedule::onEpochEnd(int epoch, double val_loss) {
  last_was_best_ = val_loss < best_loss_;  // false for NaN
  if (last_was_best_) {
    best_loss_ = val_loss;
    best_epoch_ = epoch;
    stale_epochs_ = 0;
  } else {
    ++stale_epochs_;
  }
  const bool last_epoch = epoch + 1 >= options_.epochs;
  if (options_.kind == ScheduleKind::kExponential) {
    rate_ = options_.initial_rate * std::pow(options_.decay, epoch + 1);
    if (stale_epochs_ >= options_.early_stop_patience) {
      stop_reason_ = fmt::format("no better validation loss for {} epochs", stale_epochs_);
      return Action::kStop;
    }
  } else if (stale_epochs_ >= options_.plateau_patience) {
    ++cuts_;
    stale_epochs_ = 0;
    rate_ *= options_.factor;
    if (cuts_ >= options_.max_cuts) {
      stop_reason_ = fmt::format("learning rate cut {} times", cuts_);
      return Action::kStop;
    }
    if (!last_epoch) return Action::kCutAndRestore;
  }
  if (last_epoch) {
    stop_reason_ = fmt::format("{} epochs done", options_.epochs);
    return Action::kStop;
  }
  return Action::kContinue;
}

nlohmann::json Schedule::state() const {
  return {{"rate", rate_},
          {"best_loss", best_loss_},
          {"best_epoch", best_epoch_},
          {"stale", stale_epochs_},
          {"cuts", cuts_},
          {"last_was_best", last_was_best_},
          {"stop_reason", stop_reason_}};
}

void Schedule::restore(const nlohmann::json& s) {
  try {
    rate_ = s.at("rate").get<double>();
    best_loss_ = s.at("best_loss").is_null() ? std::numeric_limits<double>::infinity()
                                             : s.at("best_loss").get<double>();
    best_epoch_ = s.at("best_epoch").get<int>();
    stale_epochs_ = s.at("stale").get<int>();
    cuts_ = s.at("cuts").get<int>();
    last_was_best_ = s.at("last_was_best").get<bool>();
    stop_reason_ = s.value("stop_reason", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("schedule state: ") + e.what());
  }
}

}  // namespace orangesim::orange
