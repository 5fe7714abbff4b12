#include "sweep/sweep_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/rng.h"

namespace orangesim::sweep {
namespace {

namespace fs = std::filesystem;

// Settings a sweep may not change: they decide which trials exist, or how they are seeded.
constexpr const char* kFixedKeys[] = {"name", "objects", "arms", "trials", "seed", "model"};

void checkSweptKey(const Config& c, const std::string& field, const std::string& key) {
  for (const char* fixed : kFixedKeys)
    if (key == fixed)
      throw Error(c.where(field) + ": '" + key +
                  "' decides which trials exist; give it in the sweep file (trials, seed) or the "
                  "base scenario, not as a swept or set value");
}

std::string resolve(const std::string& sweep_path, const std::string& file) {
  const fs::path p = file;
  return (p.is_absolute() ? p : fs::path(sweep_path).parent_path() / p).lexically_normal().string();
}

std::string yamlText(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << n;
  return out.c_str();
}

// range {from, to, count, spacing}: count values from `from` to `to`, both included.
std::vector<std::string> rangeValues(const Config& range) {
  range.allowOnly({"from", "to", "count", "spacing"});
  const double from = range.number("from"), to = range.number("to");
  const int count = range.integer("count", 0);
  if (count < 2) throw Error(range.where("count") + ": a range needs at least 2 values");
  const std::string spacing = range.text("spacing", "linear");
  if (spacing != "linear" && spacing != "log")
    throw Error(range.where("spacing") + ": '" + spacing + "' is not linear or log");
  if (spacing == "log" && !(from > 0 && to > 0))
    throw Error(range.where("from") + ": a log range needs positive ends");
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) {
    const double t = double(i) / (count - 1);
    const double v = spacing == "log" ? from * std::pow(to / from, t) : from + (to - from) * t;
    out.push_back(fmt::format("{:.6g}", v));
  }
  return out;
}

std::vector<SweepAxis> readAxes(const Config& c) {
  if (!c.has("axes")) throw Error(c.where("axes") + " is required: at least one axis to sweep");
  std::vector<SweepAxis> axes;
  const std::vector<Config> items = c.sections("axes");
  if (items.empty()) throw Error(c.where("axes") + ": at least one axis to sweep");
  for (const Config& item : items) {
    item.allowOnly({"key", "values", "range"});
    SweepAxis a;
    a.key = item.text("key");
    parseOverride(a.key + "=0");  // the key's own form
    checkSweptKey(item, "key", a.key);
    if (item.has("values") == item.has("range"))
      throw Error(item.where("key") + ": give an axis either values or a range");
    if (item.has("values")) {
      const YAML::Node values = item.node("values");
      if (!values.IsSequence()) throw Error(item.where("values") + ": expected a list of values");
      for (const YAML::Node& v : values) a.values.push_back(yamlText(v));
      if (a.values.empty()) throw Error(item.where("values") + ": needs at least one value");
    } else {
      a.values = rangeValues(item.section("range"));
    }
    for (const SweepAxis& other : axes)
      if (other.key == a.key) throw Error(item.where("key") + ": '" + a.key + "' is swept twice");
    axes.push_back(std::move(a));
  }
  return axes;
}

std::vector<SweepPoint> combine(const Sweep& s) {
  std::vector<SweepPoint> points;
  std::size_t count = 1;
  if (s.zip) {
    count = s.axes.front().values.size();
  } else {
    for (const SweepAxis& a : s.axes) count *= a.values.size();
  }
  for (std::size_t i = 0; i < count; ++i) {
    SweepPoint p;
    p.index = int(i);
    p.overrides = s.fixed;
    // Grid: the last axis varies fastest.
    std::size_t rest = i;
    std::vector<std::size_t> pick(s.axes.size());
    for (std::size_t k = s.axes.size(); k-- > 0;) {
      const std::size_t n = s.axes[k].values.size();
      pick[k] = s.zip ? i : rest % n;
      rest = s.zip ? rest : rest / n;
    }
    for (std::size_t k = 0; k < s.axes.size(); ++k) {
      const std::string& v = s.axes[k].values[pick[k]];
      p.values.emplace_back(s.axes[k].key, v);
      p.overrides.push_back({s.axes[k].key, v});
    }
    points.push_back(std::move(p));
  }
  return points;
}

// experiment: FILE or holds: [FILES], relative to the sweep file.
void readBase(const Config& c, const std::string& path, Sweep& s) {
  if (c.has("experiment")) {
    s.kind = SweepKind::kRobot;
    s.experiment = resolve(path, c.text("experiment"));
    if (!fs::exists(s.experiment)) throw Error(c.where("experiment") + ": no file " + s.experiment);
  } else {
    s.kind = SweepKind::kHold;
    for (const std::string& h : c.texts("holds")) {
      s.holds.push_back(resolve(path, h));
      if (!fs::exists(s.holds.back()))
        throw Error(c.where("holds") + ": no file " + s.holds.back());
    }
    if (s.holds.empty()) throw Error(c.where("holds") + ": needs at least one hold file");
  }
}

}  // namespace

Sweep loadSweep(const std::string& path) {
  const Config c = Config::load(path);
  c.allowOnly({"name", "experiment", "holds", "seed", "trials", "seeds", "jitter", "combine", "set",
               "axes"});
  Sweep s;
  s.path = path;
  s.name = c.text("name", fs::path(path).stem().string());
  if (c.has("experiment") == c.has("holds"))
    throw Error(c.where("experiment") +
                ": a sweep runs either a robot experiment (experiment: FILE) or holds (holds: "
                "[FILES])");
  readBase(c, path, s);
  const int seed = c.integer("seed", 1);
  if (seed < 0) throw Error(c.where("seed") + ": must not be negative");
  s.seed = std::uint64_t(seed);
  s.trials = c.integer("trials", s.trials);
  if (s.trials < 1) throw Error(c.where("trials") + ": must be at least 1");
  const std::string seeds = c.text("seeds", "common");
  if (seeds != "common" && seeds != "per_point")
    throw Error(c.where("seeds") + ": '" + seeds + "' is not common or per_point");
  s.common_seeds = seeds == "common";
  s.hold_jitter = c.number("jitter", 0.0);
  if (c.has("jitter") && s.kind != SweepKind::kHold)
    throw Error(c.where("jitter") + ": only a hold sweep moves its grasps");
  if (!(s.hold_jitter >= 0 && s.hold_jitter <= 0.02))
    throw Error(c.where("jitter") + ": must be 0 to 0.02 m");
  if (s.kind == SweepKind::kHold && s.trials > 1 && s.hold_jitter == 0)
    throw Error(c.where("trials") +
                ": a hold is deterministic: more than one trial a point needs jitter (m) to move "
                "each trial's grasp");
  const std::string how = c.text("combine", "grid");
  if (how != "grid" && how != "zip")
    throw Error(c.where("combine") + ": '" + how + "' is not grid or zip");
  s.zip = how == "zip";
  const Config set = c.section("set");
  for (const std::string& key : set.keys()) {
    checkSweptKey(set, key, key);
    s.fixed.push_back({key, yamlText(set.node(key))});
  }
  s.axes = readAxes(c);
  if (s.zip)
    for (const SweepAxis& a : s.axes)
      if (a.values.size() != s.axes.front().values.size())
        throw Error(c.where("axes") + ": zipped axes need as many values each ('" + a.key +
                    "' has " + std::to_string(a.values.size()) + ", '" + s.axes.front().key + "' " +
                    std::to_string(s.axes.front().values.size()) + ")");
  s.points = combine(s);
  return s;
}

std::string describe(const SweepPoint& point) {
  std::string out;
  for (const auto& [key, value] : point.values)
    out += (out.empty() ? "" : ", ") + key + "=" + value;
  return out;
}

std::uint64_t pointSeed(const Sweep& sweep, int point) {
  if (sweep.common_seeds) return sweep.seed;
  Rng rng = streamRng(sweep.seed, std::uint64_t(point));
  return rng() >> 1;  // fits the records' signed JSON integers
}

}  // namespace orangesim::sweep
