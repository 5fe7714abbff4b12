// core: JSON-lines results files (one record per line, appended as work finishes), read back so
// that a run stopped mid-line resumes cleanly.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace orangesim {

// The records of `path`, one JSON value per non-empty line; none for a missing file. A last line
// cut short by a stop (not JSON) is dropped and the file rewritten without it, so that appending
// goes on cleanly; any other line that is not JSON throws Error "PATH:LINE: ...".
std::vector<nlohmann::json> readJsonLines(const std::string& path);

}  // namespace orangesim
