#include "sweep/sweep_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/jsonl.h"
#include "sweep/sweep_run.h"

namespace orangesim::sweep {

namespace fs = std::filesystem;
using json = nlohmann::json;

SweepResults readSweepResults(const std::string& folder) {
  SweepResults r;
  const std::string path = folder + "/sweep.json";
  std::ifstream in(path);
  if (!in) throw Error(path + ": no sweep manifest (is " + folder + " a sweep's results folder?)");
  try {
    r.manifest = json::parse(in);
  } catch (const json::exception& e) {
    throw Error(path + ": not a sweep manifest (" + e.what() + ")");
  }
  r.records = readJsonLines(folder + "/trials.jsonl");
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    try {
      trialKey(r.records[i]);
      r.records[i].at("success").get<bool>();
      r.records[i].at("reason").get<std::string>();
    } catch (const json::exception& e) {
      throw Error(
          fmt::format("{}/trials.jsonl:{}: not a sweep record ({})", folder, i + 1, e.what()));
    }
  }
  return r;
}

void mergeSweeps(const std::vector<std::string>& folders, const std::string& out) {
  if (folders.empty()) throw Error("sweep merge: no folders given");
  std::map<std::string, std::pair<json, std::string>> by_key;  // key -> (record, folder)
  json manifest;
  for (const std::string& f : folders) {
    if (fs::exists(out) && fs::equivalent(f, out))
      throw Error("sweep merge: the output folder " + out + " is one of the shards");
    SweepResults r = readSweepResults(f);
    if (manifest.is_null()) manifest = r.manifest;
    if (r.manifest.at("digest") != manifest.at("digest"))
      throw Error(fmt::format("sweep merge: {} holds another sweep than {} (digest {} against {})",
                              f, folders.front(), r.manifest.at("digest").get<std::string>(),
                              manifest.at("digest").get<std::string>()));
    for (json& rec : r.records) {
      const std::string key = trialKey(rec);
      const auto [it, fresh] = by_key.emplace(key, std::make_pair(std::move(rec), f));
      if (!fresh)
        throw Error(
            fmt::format("sweep merge: trial {} is in both {} and {}", key, it->second.second, f));
    }
  }
  std::vector<std::string> missing;
  std::ostringstream lines;
  for (const SweepTrial& t : manifestTrials(manifest)) {
    const auto it = by_key.find(trialKey(t));
    if (it == by_key.end()) {
      missing.push_back(trialKey(t));
      continue;
    }
    lines << it->second.first.dump() << "\n";
    by_key.erase(it);
  }
  if (!missing.empty())
    throw Error(
        fmt::format("sweep merge: {} trial{} missing (the first: {}); rerun their shards "
                    "with --resume",
                    missing.size(), missing.size() > 1 ? "s are" : " is", missing.front()));
  if (!by_key.empty())
    throw Error("sweep merge: trial " + by_key.begin()->first + " (in " +
                by_key.begin()->second.second + ") is not one of the sweep's");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(out + ": cannot create: " + ec.message());
  manifest["shard"] = {1, 1};
  manifest["merged_from"] = folders;
  writeFileAtomically(out + "/sweep.json", manifest.dump(2) + "\n");
  writeFileAtomically(out + "/trials.jsonl", lines.str());
}

std::pair<double, double> wilsonInterval(int successes, int n) {
  if (n <= 0) return {0.0, 1.0};
  const double z = 1.96, p = double(successes) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {

struct Tally {
  int n = 0, held = 0;
  std::map<std::string, int> reasons;
  // Over the judged holds: the grasp's epsilon; over the disturbed ones: the pull resisted (N).
  double epsilon_sum = 0, pull_sum = 0;
  int judged = 0, pulled = 0;
};

// The judge's record inside a sweep record: a hold's own, a robot trial's "hold".
const json* holdRecord(const json& rec) {
  const json& r = rec.at("record");
  if (r.contains("epsilon")) return &r;
  if (r.contains("hold") && r.at("hold").contains("epsilon")) return &r.at("hold");
  return nullptr;
}

std::string mean(double sum, int n) { return n > 0 ? fmt::format("{:.4f}", sum / n) : ""; }

std::string valueText(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

namespace {

// (point, arm, object or "all") -> tally
using Tallies = std::map<int, std::map<std::string, std::map<std::string, Tally>>>;

Tallies tally(const std::vector<json>& records) {
  Tallies out;
  for (const json& rec : records) {
    const int p = rec.at("point").get<int>();
    const std::string arm = rec.at("arm").get<std::string>();
    for (const std::string& which : {std::string("all"), rec.at("case").get<std::string>()}) {
      Tally& t = out[p][arm][which];
      ++t.n;
      t.held += rec.at("success").get<bool>();
      ++t.reasons[rec.at("reason").get<std::string>()];
      if (const json* h = holdRecord(rec)) {
        t.epsilon_sum += h->at("epsilon").get<double>();
        ++t.judged;
        if (h->contains("disturbance")) {
          t.pull_sum += h->at("disturbance").at("pull_resisted_n").get<double>();
          ++t.pulled;
        }
      }
    }
  }
  return out;
}

std::string markdownHead(const json& m, const std::vector<std::string>& axes,
                         const std::set<std::string>& arms, std::size_t records,
                         std::size_t expected) {
  const int trials = m.at("trials").get<int>();
  std::string md = fmt::format(
      "# Sweep {}\n\n{} of {} trials ({} points, {} trial{} a point, object and arm; seeds {} "
      "from {}).\n\n",
      m.at("name").get<std::string>(), records, expected, m.at("points").size(), trials,
      trials > 1 ? "s" : "", m.at("seeds").get<std::string>(), m.at("seed").get<std::uint64_t>());
  if (records < expected)
    md += fmt::format("**{} trials are missing**: this folder is not the whole sweep.\n\n",
                      expected - records);
  md += "| point |";
  for (const std::string& a : axes) md += " " + a + " |";
  for (const std::string& arm : arms)
    md += " " + arm + ": held (95 % interval) | " + arm + ": outcomes |";
  md += "\n|---|";
  for (std::size_t i = 0; i < axes.size() + 2 * arms.size(); ++i) md += "---|";
  return md + "\n";
}

struct ReportText {
  std::string md, csv, outcomes;
};

// One point's row of the Markdown table and its lines of both CSV files.
void reportPoint(const json& point, const std::vector<std::string>& axes,
                 const std::set<std::string>& arms, Tallies& tallies, ReportText& out) {
  const int p = point.at("index").get<int>();
  std::string values, mdvalues;
  for (const std::string& a : axes) {
    const std::string v = valueText(point.at("values").at(a));
    values += csvField(v) + ",";
    mdvalues += " " + v + " |";
  }
  out.md += fmt::format("| {} |{}", p, mdvalues);
  for (const std::string& arm : arms) {
    const auto& by_case = tallies[p][arm];
    for (const auto& [which, t] : by_case) {
      const auto [lo, hi] = wilsonInterval(t.held, t.n);
      out.csv += fmt::format("{},{}{},{},{},{},{:.4f},{:.4f},{:.4f},{},{}\n", p, values, arm,
                             csvField(which), t.n, t.held, t.n ? double(t.held) / t.n : 0.0, lo, hi,
                             mean(t.epsilon_sum, t.judged), mean(t.pull_sum, t.pulled));
    }
    const auto all = by_case.find("all");
    if (all == by_case.end()) {
      out.md += " - | - |";
      continue;
    }
    const Tally& t = all->second;
    const auto [lo, hi] = wilsonInterval(t.held, t.n);
    std::string mix;
    for (const auto& [reason, count] : t.reasons) {
      mix += fmt::format("{}{} {}", mix.empty() ? "" : ", ", reason, count);
      out.outcomes += fmt::format("{},{}{},{},{}\n", p, values, arm, csvField(reason), count);
    }
    out.md += fmt::format(" {}/{} ({:.0f}-{:.0f} %) | {} |", t.held, t.n, 100 * lo, 100 * hi, mix);
  }
  out.md += "\n";
}

}  // namespace

std::string writeSweepReport(const std::string& folder) {
  const SweepResults r = readSweepResults(folder);
  const json& m = r.manifest;
  std::vector<std::string> axes;
  for (const json& a : m.at("axes")) axes.push_back(a.get<std::string>());
  std::set<std::string> arms;
  for (const json& c : m.at("cases")) arms.insert(c.at(1).get<std::string>());
  Tallies tallies = tally(r.records);
  std::string header;
  for (const std::string& a : axes) header += csvField(a) + ",";
  ReportText text;
  text.md = markdownHead(m, axes, arms, r.records.size(), manifestTrials(m).size());
  text.csv = "point," + header +
             "arm,case,trials,held,rate,wilson_low,wilson_high,mean_epsilon,mean_pull_n\n";
  text.outcomes = "point," + header + "arm,reason,count\n";
  for (const json& point : m.at("points")) reportPoint(point, axes, arms, tallies, text);
  writeFileAtomically(folder + "/report.md", text.md);
  writeFileAtomically(folder + "/report.csv", text.csv);
  writeFileAtomically(folder + "/outcomes.csv", text.outcomes);
  return text.md;
}

}  // namespace orangesim::sweep
