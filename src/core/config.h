// core: reading YAML configuration (scenarios, sweeps) with errors that name the file, the key
// and the line, and that reject unknown keys so a typo is not silently ignored.
#pragma once

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace orangesim {

// One command-line override of a scenario value, `--set KEY.PATH=VALUE`: the dotted path of a
// key (sections by name) and its value as YAML text (a number, true or false, a word, a list
// `[0.6, 0.1]`, a mapping `{a: 1}`).
struct ConfigOverride {
  std::string key;
  std::string value;
};
// Splits "KEY.PATH=VALUE" at its first '='; throws Error for no '=', an empty key or value, or
// an empty section name ("a..b").
ConfigOverride parseOverride(const std::string& text);

// A YAML mapping together with where it came from. Cheap to copy.
class Config {
 public:
  // Throws Error "PATH:LINE: ..." when the file is missing or not valid YAML, or is not a mapping.
  static Config load(const std::string& path);
  static Config parse(const std::string& text, const std::string& origin);

  // This file's tree with each override's value put at its key (sections made as needed), on a
  // copy. The readers then check overridden keys like the file's own, and their errors name
  // `--set KEY` instead of a line, so a mistyped key is refused with the nearest valid one.
  // Throws Error for a value that is not YAML or a path through a value that is not a section.
  Config withOverrides(const std::vector<ConfigOverride>& overrides) const;

  bool has(const std::string& key) const;
  // The keys of this mapping, in file order.
  std::vector<std::string> keys() const;
  // A nested mapping; an absent key gives an empty one (so every value takes its default).
  Config section(const std::string& key) const;
  // A list of mappings (messages name its items "key[i].sub"); an absent key gives none.
  std::vector<Config> sections(const std::string& key) const;
  // The value itself, whatever its kind, for a reader that takes it apart on its own (required).
  YAML::Node node(const std::string& key) const { return value(key); }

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
  bool overridden(const std::string& key) const;   // set by --set (prefix_ + key)

  YAML::Node node_;
  std::string origin_;
  std::string prefix_;  // dotted path of this section, for messages
  // The overrides withOverrides applied (their keys are dotted paths from the top), shared by
  // every section of the tree; and the file's text, which withOverrides reads afresh.
  std::shared_ptr<const std::vector<ConfigOverride>> overrides_;
  std::shared_ptr<const std::string> source_;
};

}  // namespace orangesim
