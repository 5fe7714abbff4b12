// core: whole files as text, and a stable digest of text: what readers of scenario, URDF and
// result files share.
#pragma once

#include <cstdint>
#include <string>

namespace orangesim {

// The whole of the file at `path`, bytes as they are. Throws Error "PATH: cannot open
// (what)" when it cannot be read; `what` names the kind of file in the message ("URDF").
std::string readTextFile(const std::string& path, const std::string& what = "file");

// FNV-1a, 64 bits: the same text gives the same value on every machine (not a cryptographic
// hash; it tells files and settings apart, not adversaries).
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 0xcbf29ce484222325ull);
// fnv1a as 16 hex digits.
std::string digestHex(const std::string& text);

}  // namespace orangesim
