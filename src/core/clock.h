// core: wall-clock timing of phases (trials, epochs, images) on the monotonic clock.
#pragma once

#include <chrono>

namespace orangesim {

// Seconds of wall time since `start`.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace orangesim
