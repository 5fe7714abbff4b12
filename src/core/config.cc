#include "core/config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/text_file.h"

namespace orangesim {

Config::Config(YAML::Node node, std::string origin, std::string prefix)
    : node_(std::move(node)), origin_(std::move(origin)), prefix_(std::move(prefix)) {}

namespace {

// yaml-cpp keeps a mapping's repeated key and answers lookups with its first value; a file
// that says `object_friction` twice means one of them, so it is an error at the second. A key
// that is a list or a mapping (`{[0.7, 0]: 1}`, a stray comma in a flow mapping) names nothing.
void checkKeys(const YAML::Node& node, const std::string& origin) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) checkKeys(item, origin);
  } else if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& pair : node) {
      if (!pair.first.IsScalar())
        throw fileError(origin, pair.first.Mark().line + 1,
                        "a key must be a name, not a list or a mapping");
      const std::string key = pair.first.Scalar();
      if (!seen.insert(key).second)
        throw fileError(origin, pair.first.Mark().line + 1,
                        "key '" + key + "' is there twice in one mapping");
      checkKeys(pair.second, origin);
    }
  }
}

}  // namespace

Config Config::parse(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw fileError(origin, e.mark.line + 1, "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw fileError(origin, 1, "expected a mapping of keys to values at the top");
  checkKeys(root, origin);
  Config c(root, origin, "");
  c.source_ = std::make_shared<const std::string>(text);
  return c;
}

Config Config::load(const std::string& path) { return parse(readTextFile(path), path); }

ConfigOverride parseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw Error("--set '" + text +
                "': expected KEY.PATH=VALUE (for example physics.time_step=0.002)");
  ConfigOverride o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.key.empty() || o.value.empty())
    throw Error("--set '" + text + "': both the key and the value must be given");
  if (o.key.front() == '.' || o.key.back() == '.' || o.key.find("..") != std::string::npos)
    throw Error("--set '" + text + "': '" + o.key + "' has an empty section name");
  return o;
}

namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(key.substr(start, dot - start));
  parts.push_back(key.substr(start));
  return parts;
}

// Puts `value` at parts[i..] under `node` (a mapping), making the sections on the way.
void setAt(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
           const YAML::Node& value, const std::string& key) {
  if (i + 1 == parts.size()) {
    node[parts[i]] = value;
    return;
  }
  const YAML::Node child = node[parts[i]];
  if (!child.IsDefined() || child.IsNull()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
  const YAML::Node section = node[parts[i]];
  if (!section.IsMap()) {
    std::string path;
    for (std::size_t k = 0; k <= i; ++k) path += (k ? "." : "") + parts[k];
    throw Error("--set " + key + ": '" + path +
                "' is a value, not a section; set it whole (--set " + path + "=...)");
  }
  setAt(section, parts, i + 1, value, key);
}

}  // namespace

Config Config::withOverrides(const std::vector<ConfigOverride>& overrides) const {
  if (!source_) throw Error(origin_ + ": --set applies to a whole file, not to a section");
  // A fresh tree from the file's text (a clone would lose the lines its messages name), with the
  // earlier overrides and then these.
  Config out = parse(*source_, origin_);
  auto all = std::make_shared<std::vector<ConfigOverride>>();
  if (overrides_) *all = *overrides_;
  all->insert(all->end(), overrides.begin(), overrides.end());
  for (const ConfigOverride& o : *all) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw Error("--set " + o.key + "=" + o.value + ": the value is not valid YAML (" + e.msg +
                  ")");
    }
    checkKeys(value, "--set " + o.key);
    setAt(out.node_, splitKey(o.key), 0, value, o.key);
  }
  out.overrides_ = std::move(all);
  return out;
}

bool Config::overridden(const std::string& key) const {
  if (!overrides_) return false;
  const std::string path = prefix_ + key;
  // The key itself, or a key inside a mapping that an override set whole.
  for (const ConfigOverride& o : *overrides_)
    if (path == o.key || path.compare(0, o.key.size() + 1, o.key + ".") == 0) return true;
  return false;
}

std::string Config::where(const std::string& key) const {
  if (overridden(key)) return "--set '" + prefix_ + key + "'";
  const YAML::Node n = node_[key];
  const int line =
      n.IsDefined() ? n.Mark().line + 1 : (node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0);
  return origin_ + ":" + std::to_string(line) + ": key '" + prefix_ + key + "'";
}

bool Config::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

YAML::Node Config::value(const std::string& key) const {
  if (!has(key)) throw Error(where(key) + " is required");
  return node_[key];
}

Config Config::section(const std::string& key) const {
  if (has(key) && !node_[key].IsMap()) throw Error(where(key) + ": expected a mapping");
  Config out(has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map), origin_, prefix_ + key + ".");
  out.overrides_ = overrides_;
  return out;
}

std::vector<Config> Config::sections(const std::string& key) const {
  std::vector<Config> out;
  if (!has(key)) return out;
  const YAML::Node list = node_[key];
  if (!list.IsSequence()) throw Error(where(key) + ": expected a list of mappings");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsMap())
      throw Error(origin_ + ":" + std::to_string(list[i].Mark().line + 1) + ": key '" + prefix_ +
                  key + "[" + std::to_string(i) + "]': expected a mapping");
    Config item(list[i], origin_, prefix_ + key + "[" + std::to_string(i) + "].");
    item.overrides_ = overrides_;
    out.push_back(item);
  }
  return out;
}

double Config::number(const std::string& key) const {
  const YAML::Node n = value(key);
  double v;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    throw Error(where(key) + ": expected a finite number");
  }
  return v;
}

double Config::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int Config::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  int v;
  if (!node_[key].IsScalar() || !YAML::convert<int>::decode(node_[key], v)) {
    throw Error(where(key) + ": expected a whole number");
  }
  return v;
}

bool Config::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  bool v;
  if (!node_[key].IsScalar() || !YAML::convert<bool>::decode(node_[key], v)) {
    throw Error(where(key) + ": expected true or false");
  }
  return v;
}

std::string Config::text(const std::string& key) const {
  const YAML::Node n = value(key);
  if (!n.IsScalar()) throw Error(where(key) + ": expected a string");
  return n.as<std::string>();
}

std::string Config::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<std::string> Config::texts(const std::string& key) const {
  const YAML::Node n = value(key);
  if (n.IsScalar()) return {n.as<std::string>()};
  if (!n.IsSequence()) throw Error(where(key) + ": expected a list of strings");
  std::vector<std::string> out;
  for (const auto& item : n) {
    if (!item.IsScalar()) throw Error(where(key) + ": expected a list of strings");
    out.push_back(item.as<std::string>());
  }
  return out;
}

std::vector<double> Config::numbers(const std::string& key, std::size_t count) const {
  const YAML::Node n = value(key);
  if (!n.IsSequence() || n.size() != count) {
    throw Error(where(key) + ": expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (const auto& item : n) {
    double v;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      throw Error(where(key) + ": expected a list of " + std::to_string(count) + " finite numbers");
    }
    out.push_back(v);
  }
  return out;
}

Eigen::Vector3d Config::vector3(const std::string& key) const {
  const auto v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d Config::vector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? vector3(key) : fallback;
}

void Config::allowOnly(std::initializer_list<const char*> allowed) const {
  allowOnly(std::vector<std::string>(allowed.begin(), allowed.end()));
}

namespace {

// Levenshtein's distance: the fewest single-character edits that turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The allowed key a typo most likely meant: the nearest, if within a third of its length (at
// least 2 edits); "" for none.
std::string closestKey(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& a : allowed) {
    const std::size_t d = editDistance(key, a);
    if (best.empty() || d < best_distance) {
      best = a;
      best_distance = d;
    }
  }
  return best_distance <= std::max<std::size_t>(2, best.size() / 3) ? best : "";
}

}  // namespace

void Config::allowOnly(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    const std::string closest = closestKey(key, allowed);
    // A key that --set made (a section for a deeper key gets no place in the file) is --set's.
    const bool made_by_set = overridden(key) || kv.first.Mark().line < 0;
    const std::string place =
        made_by_set ? "--set" : origin_ + ":" + std::to_string(kv.first.Mark().line + 1) + ":";
    throw Error(place + " unknown key '" + prefix_ + key + "' (" +
                (closest.empty() ? "" : "did you mean '" + prefix_ + closest + "'? ") +
                "known: " + list + ")");
  }
}

}  // namespace orangesim
