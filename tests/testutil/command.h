// tests: runs a shell command and keeps its exit status and what it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace orangesim::testing {

struct CommandResult {
  int status;       // the exit status, -1 when it did not exit (a signal)
  std::string out;  // what it wrote to stdout (and stderr, where the command sends it there)
};

// `command` runs under /bin/sh as written: add " 2>&1" to keep stderr too.
inline CommandResult runCommand(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed: " + command};
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace orangesim::testing
