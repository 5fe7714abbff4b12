// core: the one exception type orangesim throws for bad input and failed work; not for bugs
// (those are asserts).
#pragma once

#include <stdexcept>
#include <string>

namespace orangesim {

// A failure a user can act on: the message names what is wrong and where (file, line, key).
// Commands catch it at the top, print the message on one line and exit non-zero.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The work was done, but what the scenario expects of it did not happen (a CI check failed):
// commands exit 1 with it, not 2.
class ExpectationFailed : public std::runtime_error {
 public:
  explicit ExpectationFailed(const std::string& message) : std::runtime_error(message) {}
};

// "FILE:LINE: MESSAGE" (line 0 leaves the line out), the form compilers use, so editors jump there.
Error fileError(const std::string& path, int line, const std::string& message);

// `e` said of `path` ("PATH: MESSAGE"), unless its message names the path already: for callers
// that know which file a failure was about when the code that failed did not.
Error aboutFile(const std::string& path, const std::exception& e);

}  // namespace orangesim
