#include "core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include "core/error.h"

namespace orangesim {

spdlog::logger& log() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto l = spdlog::stderr_color_mt("orangesim");
    l->set_pattern("[%L] %v");
    return l;
  }();
  return *logger;
}

void setLogLevel(const std::string& level) {
  auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw Error("unknown log level '" + level + "' (use debug, info, warn, error or off)");
  }
  log().set_level(parsed);
}

}  // namespace orangesim
