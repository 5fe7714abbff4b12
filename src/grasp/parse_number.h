// grasp (internal): strict number parsing for the dataset readers — the whole token must be a
// number, so "1.5x" is an error rather than 1.5.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <string>

namespace orangesim::grasp::internal {

// Parses `token` (surrounding spaces allowed); returns false when any character is left over.
inline bool parseDouble(const std::string& token, double& value) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

inline std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace orangesim::grasp::internal
