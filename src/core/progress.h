// core: a progress bar for long loops (count, rate, time left) on stderr: redrawn in place on a
// terminal; elsewhere (a log file, a batch job) a plain line a minute, so a long run shows how it
// goes without flooding the log.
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

  // Bars redrawn in place (true) or nothing at all (false), whatever stderr is; tests use it.
  static void setEnabled(bool enabled);
  // Plain lines at most every `period` (what a non-terminal stderr gets, once a minute).
  static void setLogLines(std::chrono::milliseconds period);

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
