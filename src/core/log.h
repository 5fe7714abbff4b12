// core: the process-wide logger (spdlog, to stderr, so stdout stays for results).
#pragma once

#include <spdlog/spdlog.h>

namespace orangesim {

// The shared logger; created on first use, thread-safe.
spdlog::logger& log();

// "debug", "info", "warn" or "error"; throws Error on anything else.
void setLogLevel(const std::string& level);

}  // namespace orangesim
