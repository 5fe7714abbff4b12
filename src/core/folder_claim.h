// core: a results folder's identity, kept in a manifest beside its results (run.json,
// sweep.json): what made the folder, so that a resumed run never mixes its results with those of
// another experiment, model, seed or shard.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace orangesim {

// Writes `manifest` to `path` (atomically) when there is none. Otherwise each key of `identity`
// must hold the same value in the file as in `manifest`; throws Error naming the file, the first
// key that differs and both values ("PATH: made by another WHAT: KEY is X there, Y here; choose
// another folder"), or saying the file is not a manifest.
void claimFolder(const std::string& path, const nlohmann::json& manifest,
                 const std::vector<std::string>& identity, const std::string& what);

}  // namespace orangesim
