// core: a progress bar for long loops (count, rate, time left), drawn on stderr only when it is
// a terminal; elsewhere it stays silent so logs and CI output are not flooded.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace orangesim {

// Thread-safe: many workers may call advance(). Redraws at most every 100 ms.
class ProgressBar {
 public:
  ProgressBar(std::size_t total, std::string label, std::string unit = "it");
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void advance(std::size_t n = 1);
  // Text drawn after the rate, e.g. the running loss of a training epoch.
  void setStatus(std::string status);
  // Draws the final state and ends the line; called by the destructor if not before.
  void finish();

  std::size_t done() const { return done_.load(); }
  // Items per second since construction.
  double rate() const;
  double elapsedSeconds() const;

  // Whether bars are drawn at all (stderr is a terminal); tests may force it.
  static void setEnabled(bool enabled);

 private:
  void draw(bool final_line);

  std::size_t total_;
  std::string label_;
  std::string unit_;
  std::string status_;
  std::atomic<std::size_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
  bool finished_ = false;
};

// "1:02:03" or "2:03" for a number of seconds.
std::string formatDuration(double seconds);

}  // namespace orangesim
