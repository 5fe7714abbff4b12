// tests: results records compared across runs: the wall-clock fields differ run to run,
// everything else must not.
#pragma once

#include <initializer_list>

#include <nlohmann/json.hpp>

namespace orangesim::testing {

// `j` without its timing fields, at every depth (trial and hold records, generation logs).
inline nlohmann::json withoutTiming(nlohmann::json j, std::initializer_list<const char*> keys = {
                                                          "times_s", "plan_s", "wall_time_s",
                                                          "seconds", "trial_seconds"}) {
  if (j.is_object()) {
    for (const char* key : keys) j.erase(key);
    for (auto& [key, value] : j.items()) value = withoutTiming(value, keys);
  } else if (j.is_array()) {
    for (auto& value : j) value = withoutTiming(value, keys);
  }
  return j;
}

}  // namespace orangesim::testing
