// core: reading YAML configuration (scenarios, sweeps) with errors that name the file, the key
// and the line, and that reject unknown keys so a typo is not silently ignored.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace orangesim {

// A YAML mapping together with where it came from. Cheap to copy.
class Config {
 public:
  // Throws Error "PATH:LINE: ..." when the file is missing or not valid YAML, or is not a mapping.
  static Config load(const std::string& path);
  static Config parse(const std::string& text, const std::string& origin);

  bool has(const std::string& key) const;
  // The keys of this mapping, in file order.
  std::vector<std::string> keys() const;
  // A nested mapping; an absent key gives an empty one (so every value takes its default).
  Config section(const std::string& key) const;

  double number(const std::string& key, double fallback) const;
  double number(const std::string& key) const;  // required
  int integer(const std::string& key, int fallback) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string text(const std::string& key) const;  // required
  // A list of strings (a single string counts as a list of one).
  std::vector<std::string> texts(const std::string& key) const;
  // A list of exactly n numbers.
  std::vector<double> numbers(const std::string& key, std::size_t n) const;
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback) const;
  Eigen::Vector3d vector3(const std::string& key) const;

  // Throws Error naming the first key not in `allowed`.
  void allowOnly(std::initializer_list<const char*> allowed) const;
  void allowOnly(const std::vector<std::string>& allowed) const;

  const std::string& origin() const { return origin_; }
  // "origin:line: key 'prefix.key'" for messages about a value.
  std::string where(const std::string& key) const;

 private:
  Config(YAML::Node node, std::string origin, std::string prefix);
  YAML::Node value(const std::string& key) const;  // throws when absent

  YAML::Node node_;
  std::string origin_;
  std::string prefix_;  // dotted path of this section, for messages
};

}  // namespace orangesim
