#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace orangesim {
namespace {

int& enabledFlag() {
  static int flag = isatty(STDERR_FILENO) ? 1 : 0;
  return flag;
}

}  // namespace

void ProgressBar::setEnabled(bool enabled) { enabledFlag() = enabled ? 1 : 0; }

ProgressBar::ProgressBar(std::size_t total, std::string label, std::string unit)
    : total_(total),
      label_(std::move(label)),
      unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

double ProgressBar::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressBar::rate() const {
  double t = elapsedSeconds();
  return t > 0 ? static_cast<double>(done_.load()) / t : 0.0;
}

void ProgressBar::advance(std::size_t n) {
  done_ += n;
  if (!enabledFlag()) return;
  auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(false);
}

void ProgressBar::setStatus(std::string status) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = std::move(status);
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (enabledFlag()) draw(true);
}

void ProgressBar::draw(bool final_line) {
  constexpr int kWidth = 30;
  std::size_t done = done_.load();
  double fraction = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  int filled = static_cast<int>(fraction * kWidth);
  double r = rate();
  double left = r > 0 ? static_cast<double>(total_ - std::min(done, total_)) / r : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::string line = fmt::format("\r{} [{}] {}/{} {:.1f} {}/s, {} left", label_, bar, done, total_,
                                 r, unit_, formatDuration(left));
  if (final_line) {
    line = fmt::format("\r{} [{}] {}/{} {:.1f} {}/s, {} elapsed", label_, bar, done, total_, r,
                       unit_, formatDuration(elapsedSeconds()));
  }
  if (!status_.empty()) line += ", " + status_;
  std::fputs(line.c_str(), stderr);
  std::fputs(final_line ? "\n" : "\033[K", stderr);
  std::fflush(stderr);
}

std::string formatDuration(double seconds) {
  long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace orangesim
