// core: a small table of strings that prints as aligned text (terminals), Markdown (docs) or
// CSV (scripts). Used for every results table orangesim writes.
#pragma once

#include <string>
#include <vector>

namespace orangesim {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::string toText() const;
  std::string toMarkdown() const;
  std::string toCsv() const;
};

// Writes `text` to `path`, replacing it; throws Error naming the path when that fails.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace orangesim
