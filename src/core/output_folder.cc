#include "core/output_folder.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <unistd.h>

#include "core/error.h"

namespace orangesim {
namespace fs = std::filesystem;

void prepareOutputFolder(const std::string& dir, ExistingOutput existing, const std::string& flag) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(dir + ": is a file, not a folder");
  if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec)) {
    if (existing == ExistingOutput::kRefuse) {
      const auto entries = std::distance(fs::directory_iterator(dir), fs::directory_iterator());
      throw Error(fmt::format(
          "{}: holds {} entries already; pass {} to replace them, or choose another folder", dir,
          entries, flag));
    }
    // --overwrite empties a results folder, never a home, the root or a repository.
    const fs::path canonical = fs::weakly_canonical(dir, ec);
    const char* home = std::getenv("HOME");
    if (canonical == canonical.root_path() ||
        (home && canonical == fs::weakly_canonical(home, ec)) || fs::exists(canonical / ".git"))
      throw Error(dir +
                  ": will not empty it (the root, a home or a repository folder); choose "
                  "a folder of its own for the output");
    for (const auto& e : fs::directory_iterator(dir)) {
      fs::remove_all(e.path(), ec);
      if (ec) throw Error(e.path().string() + ": cannot remove it: " + ec.message());
    }
  }
  const bool made = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  const std::string probe = fmt::format("{}/.orangesim-write-test-{}", dir, ::getpid());
  const bool writable = bool(std::ofstream(probe));
  fs::remove(probe, ec);
  // A folder made only to be checked goes again: a command that fails later leaves nothing.
  if (made) fs::remove(dir, ec);
  if (!writable) throw Error(dir + ": cannot write in the folder");
}

}  // namespace orangesim
