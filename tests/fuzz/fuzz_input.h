// tests/fuzz: what the libFuzzer targets share. A reader given any bytes either returns or throws
// orangesim::Error (bad input, said); anything else that escapes (another exception, a crash, a
// sanitizer report) is a finding, and libFuzzer keeps the input that caused it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace orangesim::fuzz {

// The input as a file (the readers take paths), in a folder of this process's own, which stays
// for the next input: NAME is the file name the reader sees.
inline std::string asFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    const std::string d = "/tmp/orangesim_fuzz_" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// Runs `read`; orangesim::Error is the answer to bad input, anything else escapes to libFuzzer.
template <typename Read>
void refusesOrReads(Read read) {
  try {
    read();
  } catch (const orangesim::Error&) {
  }
}

}  // namespace orangesim::fuzz
