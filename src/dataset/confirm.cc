#include "dataset/confirm.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/jsonl.h"
#include "core/log.h"
#include "core/progress.h"
#include "core/text_file.h"
#include "core/units.h"
#include "core/worker_pool.h"
#include "dataset/annotation_trial.h"
#include "dataset/scene_file.h"
#include "grasp/dataset.h"
#include "grasp/jacquard.h"
#include "trial/placement.h"

namespace orangesim::dataset {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void checkOptions(const ConfirmOptions& o) {
  if (!(o.jitter >= 0 && o.jitter <= 0.05))
    throw Error("dataset confirm: --jitter must be within 0 and 0.05 m");
  if (!(o.turn >= 0 && o.turn <= kPi / 4))
    throw Error("dataset confirm: --turn must be within 0 and 45 degrees");
  if (o.repeats < 1 || o.repeats > 10)
    throw Error("dataset confirm: --repeats must be within 1 and 10");
  if (o.dataset.empty() || o.out.empty())
    throw Error("dataset confirm: give the source set and the folder to write");
  if (fs::weakly_canonical(o.dataset) == fs::weakly_canonical(o.out))
    throw Error("dataset confirm: --out must be another folder than the source set");
}

// The jaw (cm, of those the trial knows) a line was written for: its pads' pixels at the depth
// of its centre, as the generator wrote them (0.01 * jaw * fx / depth).
int jawOfLine(const grasp::GraspRect& rect, double depth_m, double fx) {
  const double cm = rect.jaw * depth_m / (0.01 * fx);
  int best = 2;
  for (int jaw : {1, 2, 3, 4, 6})
    if (std::abs(jaw - cm) < std::abs(best - cm)) best = jaw;
  return best;
}

// The source's generation.json with this run's section: what OUT was made from.
json outputOptions(const ConfirmOptions& o) {
  const std::string path = o.dataset + "/generation.json";
  std::ifstream in(path);
  if (!in)
    throw Error(path +
                ": missing (dataset confirm needs a set made by `orangesim dataset generate`)");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw Error(path + ": not JSON (" + e.what() + ")");
  }
  j["confirmed"] = {{"source", fs::absolute(o.dataset).lexically_normal().string()},
                    {"jitter_m", o.jitter},
                    {"turn_rad", o.turn},
                    {"repeats", o.repeats},
                    {"seed", o.seed}};
  return j;
}

// The images OUT's log holds already, by name, with their records. A last line cut short by a
// stop is dropped (that image is confirmed again); any other line that is not a record is an
// error, never taken for one cut short.
std::map<std::string, json> loggedImages(const std::string& log_path) {
  std::map<std::string, json> done;
  const std::vector<json> lines = readJsonLines(log_path);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      done[lines[i].at("image").get<std::string>()] = lines[i];
    } catch (const json::exception& e) {
      throw Error(fmt::format("{}:{}: not a confirmation record ({})", log_path, i + 1, e.what()));
    }
  }
  return done;
}

// OUT/<object>/ for every object of the set, each source file but the grasps and candidate
// logs linked into it.
void mirrorObjects(const grasp::Dataset& dataset, const std::string& out) {
  std::set<std::string> objects;
  for (const grasp::Sample& s : dataset.samples()) objects.insert(s.object);
  for (const std::string& object : objects) {
    const fs::path from = fs::absolute(fs::path(dataset.root()) / object);
    const fs::path to = fs::path(out) / object;
    fs::create_directories(to);
    for (const auto& entry : fs::directory_iterator(from)) {
      const std::string name = entry.path().filename().string();
      const auto ends = [&](const std::string& tail) {
        return name.size() >= tail.size() &&
               name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
      };
      if (ends("_grasps.txt") || ends("_candidates.jsonl") || ends(".tmp")) continue;
      const fs::path link = to / name;
      if (!fs::exists(fs::symlink_status(link))) fs::create_symlink(entry.path(), link);
    }
  }
}

// One image: every line executed `repeats` times, jittered; its confirmed lines written.
json confirmImage(const grasp::Dataset& dataset, std::size_t index, const ConfirmOptions& o,
                  const std::string& root) {
  const auto start = std::chrono::steady_clock::now();
  const grasp::Sample& sample = dataset.samples().at(index);
  const SceneFile scene = readSceneFile(sceneFileOf(sample.grasps));
  const cv::Mat depth = dataset.depth(index);
  const render::Camera camera(scene.intrinsics, scene.camera_pose);
  const double fx = scene.intrinsics.fx;
  const std::vector<grasp::GraspRect> lines = dataset.grasps(index);
  std::vector<int> line_jaws;
  std::set<int> jaws;
  for (const grasp::GraspRect& rect : lines) {
    const double d = trial::centreDepth(depth, rect.center.row, rect.center.col);
    line_jaws.push_back(d > 0 ? jawOfLine(rect, d, fx) : 2);
    jaws.insert(line_jaws.back());
  }
  std::optional<GraspTrials> trials;
  if (!lines.empty())
    trials.emplace(scene.scene, root, scene.trial, std::vector<int>(jaws.begin(), jaws.end()));
  Rng rng = streamRng(imageSeed(o.seed, sample.name), 0);
  std::string kept;
  int kept_count = 0;
  long executed = 0;
  std::map<std::string, int> reasons;  // the first failure of each line not kept
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const double d = trial::centreDepth(depth, lines[l].center.row, lines[l].center.col);
    std::string failure;
    for (int r = 0; r < o.repeats && failure.empty(); ++r) {
      const grasp::GraspRect moved = jitteredRect(lines[l], d, fx, o.jitter, o.turn, rng);
      trial::PlacedGrasp g;
      if (!(d > 0) || !trial::graspFromRect(moved, depth, camera, scene.candidates.placement, g,
                                            scene.candidates.aim())) {
        failure = "not placed";
        break;
      }
      const TrialOutcome t = trials->run(g, line_jaws[l]);
      ++executed;
      if (!t.success) failure = t.reason;
    }
    if (failure.empty()) {
      kept += grasp::toJacquardLine(lines[l]) + "\n";
      ++kept_count;
    } else {
      ++reasons[failure];
    }
  }
  const fs::path out_file = fs::path(o.out) / sample.object / fs::path(sample.grasps).filename();
  writeFileAtomically(out_file.string(), kept);
  return {
      {"image", sample.name},
      {"family", scene.family},
      {"lines", lines.size()},
      {"kept", kept_count},
      {"trials", executed},
      {"failures", reasons},
      {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()}};
}

// Makes OUT, or checks that it holds this very run (with --resume), and records the options;
// returns the images its log holds.
std::map<std::string, json> prepareOut(const ConfirmOptions& o) {
  const json options = outputOptions(o);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the folder: " + ec.message());
  const std::string options_path = o.out + "/generation.json";
  const std::string log_path = o.out + "/confirm_log.jsonl";
  if (fs::exists(options_path)) {
    std::ifstream in(options_path);
    json there;
    try {
      there = json::parse(in);
    } catch (const json::exception&) {
      // Unreadable: it differs from the options, and the error below says so.
    }
    if (there != options)
      throw Error(o.out +
                  ": holds a set confirmed from another source or with other options; choose "
                  "another folder");
  }
  std::map<std::string, json> done = loggedImages(log_path);
  if (!done.empty() && !o.resume)
    throw Error(fmt::format("{}: holds {} confirmed images already; pass --resume to go on", o.out,
                            done.size()));
  writeFileAtomically(options_path, options.dump(2) + "\n");
  return done;
}

void account(ConfirmSummary& s, const json& record) {
  const long lines = record.at("lines").get<long>();
  const long kept = record.at("kept").get<long>();
  s.lines += lines;
  s.kept += kept;
  s.trials += record.at("trials").get<long>();
  s.images_with_grasps_before += lines > 0;
  s.images_with_grasps_after += kept > 0;
}

}  // namespace

grasp::GraspRect jitteredRect(const grasp::GraspRect& rect, double depth_m, double fx,
                              double jitter, double turn, Rng& rng) {
  grasp::GraspRect moved = rect;
  const double pixels = depth_m > 0 ? jitter * fx / depth_m : 0;
  const double direction = uniform(rng, 0, 2 * kPi);
  moved.center.col += pixels * std::cos(direction);
  moved.center.row += pixels * std::sin(direction);
  moved.angle = grasp::wrapAngle(rect.angle + (uniformInt(rng, 0, 1) ? turn : -turn));
  return moved;
}

std::uint64_t imageSeed(std::uint64_t seed, const std::string& image) {
  return fnv1a(image, 1469598103934665603ull) ^ (seed * 0x9E3779B97F4A7C15ull);
}

ConfirmSummary confirmDataset(const ConfirmOptions& o, const std::string& root) {
  checkOptions(o);
  const auto start = std::chrono::steady_clock::now();
  grasp::Dataset dataset = grasp::Dataset::open(o.dataset, grasp::DatasetFormat::kJacquard);
  const std::map<std::string, json> done = prepareOut(o);
  mirrorObjects(dataset, o.out);

  ConfirmSummary summary;
  summary.images = int(dataset.size());
  std::vector<int> todo;
  for (std::size_t i = 0; i < dataset.size(); ++i) {
    const auto it = done.find(dataset.samples()[i].name);
    if (it == done.end()) {
      todo.push_back(int(i));
    } else {
      account(summary, it->second);
      ++summary.resumed;
    }
  }
  const std::string log_path = o.out + "/confirm_log.jsonl";
  std::ofstream log_out(log_path, std::ios::app);
  if (!log_out) throw Error(log_path + ": cannot write");
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(todo.size(), "confirm", "img");
  WorkerPool pool;
  pool.jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  runInWorkers(
      pool, todo,
      [&](int i) {
        try {
          return confirmImage(dataset, std::size_t(i), o, root).dump();
        } catch (const std::exception& e) {
          throw Error(fmt::format("{}: {}", dataset.samples()[std::size_t(i)].name, e.what()));
        }
      },
      [&](int, const std::string& line) {
        log_out << line << "\n" << std::flush;
        account(summary, json::parse(line));
        if (bar) {
          bar->setStatus(fmt::format("{:.1f} % of the lines kept",
                                     100.0 * summary.kept / std::max(1L, summary.lines)));
          bar->advance();
        }
      });
  if (bar) bar->finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace orangesim::dataset
