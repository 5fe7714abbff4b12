#include "core/error.h"

namespace orangesim {

Error fileError(const std::string& path, int line, const std::string& message) {
  if (line > 0) return Error(path + ":" + std::to_string(line) + ": " + message);
  return Error(path + ": " + message);
}

Error aboutFile(const std::string& path, const std::exception& e) {
  const std::string message = e.what();
  if (message.rfind(path, 0) == 0) return Error(message);
  return Error(path + ": " + message);
}

}  // namespace orangesim
