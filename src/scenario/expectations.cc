#include "scenario/expectations.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "scenario/detail_fields.h"
#include "trial/robot_trial.h"

namespace orangesim::scenario {
namespace {

using nlohmann::json;

// A record's outcome with the hold judge's spaces as underscores ("sim error" -> sim_error).
std::string outcomeOf(const json& record) {
  std::string reason = record.value("reason", std::string());
  std::replace(reason.begin(), reason.end(), ' ', '_');
  return reason;
}

bool isHeld(const json& record) { return record.value("held", outcomeOf(record) == "held"); }

std::string armOf(const json& record) {
  if (record.contains("arm")) return record["arm"].get<std::string>();
  return record.value("effector", std::string());
}

std::vector<std::string> outcomes(const Config& c, const std::string& key) {
  std::vector<std::string> out = c.has(key) ? c.texts(key) : std::vector<std::string>{};
  for (const std::string& o : out) {
    const auto& known = trial::kTrialOutcomes;
    if (std::find(std::begin(known), std::end(known), o) == std::end(known))
      throw Error(c.where(key) + ": '" + o + "' is not a trial outcome (" +
                  fmt::format("{}", fmt::join(std::begin(known), std::end(known), ", ")) + ")");
  }
  return out;
}

HeldRule readHeldRule(const Config& c) {
  c.allowOnly({"arm", "object", "min", "min_rate"});
  HeldRule r;
  r.arm = c.text("arm", "");
  r.object = c.text("object", "");
  if (c.has("min")) r.min = internal::wholeInRange(c, "min", 0, 0, 1000000, "held trials");
  if (c.has("min_rate")) r.min_rate = internal::fraction(c, "min_rate", 0);
  if (r.min.has_value() == r.min_rate.has_value())
    throw Error(c.origin() + ": a held rule needs one of min and min_rate");
  r.where = c.where(c.has("min") ? "min" : "min_rate");
  return r;
}

// The value at a dotted path of `record`, when it is a number there.
std::optional<double> figureOf(const json& record, const std::string& path) {
  const json* at = &record;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot - start);
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!at->is_number()) return std::nullopt;
  return at->get<double>();
}

}  // namespace

bool Expectations::empty() const {
  return held.empty() && never.empty() && always.empty() && figures.empty() &&
         !max_wall_time.has_value();
}

Expectations readExpectations(const Config& c) {
  c.allowOnly({"held", "never", "always", "figures", "wall_time"});
  Expectations e;
  for (const Config& rule : c.sections("held")) e.held.push_back(readHeldRule(rule));
  e.never = outcomes(c, "never");
  e.always = outcomes(c, "always");
  const Config figures = c.section("figures");
  for (const std::string& path : figures.keys()) {
    const Config bound = figures.section(path);
    bound.allowOnly({"min", "max"});
    FigureBound b{path, std::nullopt, std::nullopt, figures.where(path)};
    if (bound.has("min")) b.min = bound.number("min");
    if (bound.has("max")) b.max = bound.number("max");
    if (!b.min && !b.max) throw Error(b.where + ": give min, max or both");
    e.figures.push_back(b);
  }
  if (c.has("wall_time")) {
    const Config wall = c.section("wall_time");
    wall.allowOnly({"max"});
    e.max_wall_time = internal::inRange(wall, "max", 0, 0.001, 1e6, "s");
  }
  return e;
}

Verdict judgeExpectations(const Expectations& e, const std::vector<json>& records,
                          double wall_time_s) {
  Verdict v;
  auto say = [&](bool ok, const std::string& text) { (ok ? v.passed : v.failed).push_back(text); };
  for (const HeldRule& r : e.held) {
    int trials = 0, held = 0;
    for (const json& t : records) {
      if ((!r.arm.empty() && armOf(t) != r.arm) ||
          (!r.object.empty() && t.value("object", std::string()) != r.object))
        continue;
      ++trials;
      held += isHeld(t);
    }
    const std::string which = fmt::format("{}{}{}", r.arm.empty() ? "all arms" : r.arm,
                                          r.object.empty() ? "" : ", ", r.object);
    if (r.min)
      say(held >= *r.min, fmt::format("held >= {} ({}): {} of {}", *r.min, which, held, trials));
    else
      say(trials > 0 && held >= *r.min_rate * trials,
          fmt::format("held rate >= {} ({}): {} of {}", *r.min_rate, which, held, trials));
  }
  for (const std::string& o : e.never) {
    const auto n = std::count_if(records.begin(), records.end(),
                                 [&](const json& t) { return outcomeOf(t) == o; });
    say(n == 0, fmt::format("never {}: {} of {} trials", o, n, records.size()));
  }
  if (!e.always.empty()) {
    const auto n = std::count_if(records.begin(), records.end(), [&](const json& t) {
      return std::find(e.always.begin(), e.always.end(), outcomeOf(t)) != e.always.end();
    });
    say(!records.empty() && std::size_t(n) == records.size(),
        fmt::format("always {}: {} of {} trials", fmt::join(e.always, " or "), n, records.size()));
  }
  for (const FigureBound& b : e.figures) {
    int recorded = 0, outside = 0;
    for (const json& t : records) {
      const std::optional<double> x = figureOf(t, b.path);
      if (!x) continue;
      ++recorded;
      outside += (b.min && *x < *b.min) || (b.max && *x > *b.max);
    }
    const std::string range = fmt::format("[{}, {}]", b.min ? fmt::format("{}", *b.min) : "-inf",
                                          b.max ? fmt::format("{}", *b.max) : "inf");
    if (recorded == 0)
      say(false, fmt::format("{} in {}: no trial records {}", b.path, range, b.path));
    else
      say(outside == 0,
          fmt::format("{} in {}: {} of {} outside", b.path, range, outside, recorded));
  }
  if (e.max_wall_time)
    say(wall_time_s <= *e.max_wall_time,
        fmt::format("wall time <= {} s: {:.1f} s", *e.max_wall_time, wall_time_s));
  return v;
}

std::string verdictMarkdown(const Verdict& v) {
  std::string md = fmt::format("\n## Expectations: {} ({} met, {} not)\n\n",
                               v.ok() ? "PASS" : "FAIL", v.passed.size(), v.failed.size());
  for (const std::string& f : v.failed) md += "- FAIL " + f + "\n";
  for (const std::string& p : v.passed) md += "- pass " + p + "\n";
  return md;
}

}  // namespace orangesim::scenario
