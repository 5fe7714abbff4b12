#include "core/atomic_file.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace orangesim {

void writeFileAtomically(const std::string& path, const std::string& contents) {
  {
    std::ofstream out(path + ".tmp", std::ios::binary | std::ios::trunc);
    out << contents;
    if (!out.flush()) throw Error(path + ": cannot write");
  }
  moveIntoPlace(path + ".tmp", path);
}

void moveIntoPlace(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) throw Error(to + ": cannot move the file into place: " + ec.message());
}

}  // namespace orangesim
