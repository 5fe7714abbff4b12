#include "core/text_file.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw fileError(path, 0, "cannot read " + what);
  return text.str();
}

std::uint64_t fnv1a(const std::string& text, std::uint64_t h) {
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string digestHex(const std::string& text) { return fmt::format("{:016x}", fnv1a(text)); }

}  // namespace orangesim
