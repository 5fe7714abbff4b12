// tests: the message of the orangesim::Error a call throws ("" when it throws none), so tests
// can assert on what a user would read.
#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace orangesim::testing {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace orangesim::testing
