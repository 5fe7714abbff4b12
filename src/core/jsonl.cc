#include "core/jsonl.h"

#include <fstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/log.h"

namespace orangesim {

std::vector<nlohmann::json> readJsonLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  if (!in) return out;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  in.close();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      out.push_back(nlohmann::json::parse(lines[i]));
    } catch (const nlohmann::json::exception& e) {
      if (i + 1 < lines.size())
        throw Error(fmt::format("{}:{}: not a JSON record ({})", path, i + 1, e.what()));
      log().warn("{}: dropping its last line, cut short ({})", path, e.what());
      std::ofstream rewrite(path, std::ios::trunc);
      for (std::size_t k = 0; k < i; ++k) rewrite << lines[k] << "\n";
      if (!rewrite) throw Error(path + ": cannot rewrite it without its cut-short last line");
    }
  }
  return out;
}

}  // namespace orangesim
