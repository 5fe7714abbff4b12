// core: files written beside their final name and renamed over it, so that a reader, or a run
// resumed after a stop, never sees half a file.
#pragma once

#include <string>

namespace orangesim {

// Writes `contents` to PATH.tmp, then renames it to PATH. Throws Error naming PATH.
void writeFileAtomically(const std::string& path, const std::string& contents);

// Renames FROM over TO (both in one folder). Throws Error naming TO.
void moveIntoPlace(const std::string& from, const std::string& to);

}  // namespace orangesim
