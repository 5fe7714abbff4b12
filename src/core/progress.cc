#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace orangesim {
namespace {

// A terminal gets a bar redrawn in place; a log file (a batch job's, a redirected run's) gets a
// plain line a minute, so a long run shows how it goes without flooding the file.
enum class Mode { kOff, kBar, kLogLines };
constexpr auto kBarPeriod = std::chrono::milliseconds(100);

std::chrono::milliseconds& logPeriod() {
  static std::chrono::milliseconds period = std::chrono::seconds(60);
  return period;
}

Mode& mode() {
  static Mode m = isatty(STDERR_FILENO) ? Mode::kBar : Mode::kLogLines;
  return m;
}

}  // namespace

void ProgressBar::setEnabled(bool enabled) { mode() = enabled ? Mode::kBar : Mode::kOff; }

void ProgressBar::setLogLines(std::chrono::milliseconds period) {
  mode() = Mode::kLogLines;
  logPeriod() = period;
}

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
  if (mode() == Mode::kOff) return;
  auto now = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  const auto period = mode() == Mode::kBar ? std::chrono::steady_clock::duration(kBarPeriod)
                                           : std::chrono::steady_clock::duration(logPeriod());
  if (!lock.owns_lock() || now - last_draw_ < period) return;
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
  // A log line at the end only when the run was long enough to have logged before.
  if (mode() == Mode::kBar || (mode() == Mode::kLogLines && last_draw_ != start_)) draw(true);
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
  const bool in_place = mode() == Mode::kBar;
  std::string line = fmt::format("{}{} [{}] {}/{} {:.1f} {}/s, {} left", in_place ? "\r" : "",
                                 label_, bar, done, total_, r, unit_, formatDuration(left));
  if (final_line) {
    line = fmt::format("{}{} [{}] {}/{} {:.1f} {}/s, {} elapsed", in_place ? "\r" : "", label_, bar,
                       done, total_, r, unit_, formatDuration(elapsedSeconds()));
  }
  if (!status_.empty()) line += ", " + status_;
  std::fputs(line.c_str(), stderr);
  std::fputs(final_line || !in_place ? "\n" : "\033[K", stderr);
  std::fflush(stderr);
}

std::string formatDuration(double seconds) {
  long s = static_cast<long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace orangesim
