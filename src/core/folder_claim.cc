#include "core/folder_claim.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"

namespace orangesim {

void claimFolder(const std::string& path, const nlohmann::json& manifest,
                 const std::vector<std::string>& identity, const std::string& what) {
  if (!std::filesystem::exists(path)) {
    writeFileAtomically(path, manifest.dump(2) + "\n");
    return;
  }
  nlohmann::json found;
  try {
    found = nlohmann::json::parse(readTextFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not a {} manifest ({})", path, what, e.what()));
  }
  if (!found.is_object()) throw Error(fmt::format("{}: not a {} manifest", path, what));
  for (const std::string& key : identity) {
    const nlohmann::json there = found.value(key, nlohmann::json()),
                         here = manifest.value(key, nlohmann::json());
    if (there != here)
      throw Error(
          fmt::format("{}: made by another {}: {} is {} there, {} here; choose another "
                      "folder",
                      path, what, key, there.dump(), here.dump()));
  }
}

}  // namespace orangesim
