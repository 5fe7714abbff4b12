#include "dataset/dataset_generation.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "core/worker_pool.h"
#include "dataset/detail_layout.h"
#include "dataset/scene_file.h"

namespace orangesim::dataset {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace internal;

// Bumped whenever the code changes what an image holds for given options (objects, drop,
// camera, candidates, trial), so that --resume does not mix two generators in one folder.
// 2: objects named "<number>_<family>"; a YCB object's family is its id.
// 3: a scene view's carried grasps are executed again from its own rectangle.
// Options that came later are recorded only when they differ from what came before (below), so
// a set made before resumes as it was made: centres drawn only where a grasp can be centred
// ("centres": "graspable") are the default now, centres anywhere on the mask what came before.
constexpr int kGeneratorVersion = 3;

// Everything that decides an image's content (not how many images, nor how many processes).
json contentOptions(const DatasetOptions& o) {
  json families = json::array();
  for (ObjectFamily f : o.families) families.push_back(toString(f));
  const CandidateOptions& c = o.candidates;
  const trial::PlacementOptions& p = c.placement;
  const ObjectRanges& r = o.ranges;
  json j = {{"generator", kGeneratorVersion},
            {"families", o.ycb ? json("ycb") : families},
            {"views", o.views},
            {"seed", o.seed},
            {"image_size", o.image_size},
            {"fov_deg", o.fov_deg},
            {"distance", {o.min_distance, o.max_distance}},
            {"max_tilt_deg", o.max_tilt_deg},
            {"candidates",
             {c.centers, c.angles, c.margin, p.max_opening, c.min_width, p.descent, p.pad_reach,
              p.plane_clearance}},
            {"jaws_cm", o.jaws},
            {"trial", trialJson(o.trial)},
            {"ranges",
             {r.max_stroke, r.max_length, r.density_min, r.density_max, r.max_mass, r.friction_min,
              r.friction_max}},
            {"settle_time", o.settle_time}};
  // Recorded only when used: datasets made before these options existed stay resumable.
  if (o.upright > 0) j["upright"] = o.upright;
  if (o.table > 0) j["table"] = o.table;
  if (o.first_object > 0) j["first_object"] = o.first_object;
  if (o.min_tilt_deg > 0) j["min_tilt_deg"] = o.min_tilt_deg;
  if (o.candidates.antipodal_deg > 0) j["antipodal_deg"] = o.candidates.antipodal_deg;
  if (o.scene_views > 1) j["scene_views"] = o.scene_views;
  if (c.approach != trial::ApproachAxis::kOpticalAxis) j["approach"] = toString(c.approach);
  if (c.centres == CentreSampling::kGraspable) j["centres"] = "graspable";
  if (c.min_margin != c.margin) {
    j["min_margin"] = c.min_margin;
    j["finger_thickness"] = c.finger_thickness;
  }
  // A shard records the whole set's size too: what its merge checks every image of.
  if (o.shard_count > 1)
    j["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}, {"images", o.images}};
  return j;
}

// A dataset folder records the options its images were made with (generation.json); going on
// with other ones would mix two datasets in one folder.
void checkSameOptions(const DatasetOptions& o) {
  const std::string path = o.out + "/generation.json";
  const json now = contentOptions(o);
  if (fs::exists(path)) {
    std::ifstream in(path);
    json before;
    try {
      before = json::parse(in);
    } catch (const json::exception& e) {
      throw Error(path + ": unreadable (" + e.what() + ")");
    }
    // Both ways: an option recorded only when used (upright, say) may be missing from either.
    json keys = now;
    keys.update(before);
    for (const auto& [key, unused] : keys.items()) {
      const json was = before.value(key, json()), is = now.value(key, json());
      if (was != is)
        throw Error(
            fmt::format("{}: this dataset was made with {} = {}, not {}; use the same "
                        "options to go on, or another folder",
                        o.out, key, was.dump(), is.dump()));
    }
  } else {
    writeFileAtomically(path, now.dump(1) + "\n");
  }
}

void checkOptions(const DatasetOptions& o) {
  if (o.out.empty()) throw Error("dataset generate: no output folder");
  if (o.images < 1) throw Error("dataset generate: --images must be at least 1");
  if (o.views < 1) throw Error("dataset generate: --views must be at least 1");
  if (o.scene_views < 1 || (!o.ycb && o.scene_views > o.views))
    throw Error("dataset generate: --scene-views must be within 1 and --views");
  if (o.jobs < 1) throw Error("dataset generate: --jobs must be at least 1");
  if (o.families.empty() && !o.ycb) throw Error("dataset generate: no object families");
  if (o.jaws.empty()) throw Error("dataset generate: no jaw sizes");
  if (o.min_distance <= 0 || o.max_distance < o.min_distance)
    throw Error("dataset generate: the camera distance range is empty");
  if (o.max_tilt_deg < 0 || o.max_tilt_deg > 60)
    throw Error("dataset generate: --max-tilt must be within 0 to 60 degrees");
  if (o.min_tilt_deg < 0 || o.min_tilt_deg > o.max_tilt_deg)
    throw Error("dataset generate: --min-tilt must be within 0 and --max-tilt");
  if (!(o.upright >= 0 && o.upright <= 1))
    throw Error("dataset generate: --upright must be a share within 0 and 1");
  if (o.first_object < 0 || (o.ycb && o.first_object > 0))
    throw Error("dataset generate: --first-object must be 0 or more, and 0 for the YCB set");
  if (!(o.table >= 0 && o.table <= 1))
    throw Error("dataset generate: --table must be a share within 0 and 1");
  if (!(o.candidates.antipodal_deg >= 0 && o.candidates.antipodal_deg <= 90))
    throw Error("dataset generate: --antipodal must be within 0 (off) and 90 degrees");
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw Error("dataset generate: --shard must be K/N with 1 <= K <= N");
}

// The drops to make, each by its first image: those with an image without a grasps file (it is
// written last), after checking that the folder may be gone on with.
std::vector<int> scenesToMake(const DatasetOptions& o, DatasetSummary& summary) {
  std::vector<int> todo;
  int existing = 0;
  for (int i = 0; i < o.images; ++i) {
    const std::vector<int> scene = sceneImagesOf(o, i);
    if (scene[0] != i) continue;
    if (slotOf(o, i).object % o.shard_count != o.shard_index - 1) continue;  // another shard's
    int done = 0;
    for (int j : scene)
      done += fs::exists(imageStem(o, j, objectNameOf(o, slotOf(o, j).object)) + "_grasps.txt");
    existing += done;
    if (done == int(scene.size()))
      summary.resumed += done;
    else
      todo.push_back(i);
  }
  if (existing > 0 && !o.resume)
    throw Error(
        fmt::format("{}: holds {} images of this dataset already; pass --resume to go on "
                    "or choose another folder",
                    o.out, existing));
  checkSameOptions(o);
  return todo;
}

json recordsJson(const std::vector<ImageRecord>& records) {
  json j = json::array();
  for (const ImageRecord& r : records) j.push_back(imageRecordJson(r));
  return j;
}

// Makes the drops of `todo` in worker processes (whole objects each: object % jobs, so no two
// write one object's folder), handing each finished image's record to `account`.
// Returns the number of processes.
int makeScenes(const DatasetOptions& o, const std::string& root, const std::vector<int>& todo,
               const std::function<void(const ImageRecord&)>& account) {
  int jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  if (jobs > 1 && glProcess() == getpid()) {
    log().warn(
        "dataset: this process has rendered already, so it cannot fork workers safely; "
        "working in one process");
    jobs = 1;
  }
  WorkerPool pool;
  pool.jobs = jobs;
  // A shard holds every Nth object: its own count of them shares them out evenly.
  pool.worker_of = [&](int i) { return slotOf(o, i).object / o.shard_count; };
  try {
    runInWorkers(
        pool, todo,
        [&](int i) {
          if (jobs == 1) return recordsJson(generateScene(o, root, i)).dump();
          try {
            return recordsJson(generateScene(o, root, i)).dump();
          } catch (const std::exception& e) {
            throw Error(fmt::format("image {}: {}", i, e.what()));
          }
        },
        [&](int, const std::string& line) {
          for (const json& r : json::parse(line)) account(imageRecordFromJson(r));
        });
  } catch (const Error& e) {
    if (jobs == 1) throw;
    throw Error(std::string("dataset generate: ") + e.what() +
                " (the images done are kept; --resume goes on)");
  }
  return jobs;
}

}  // namespace

DatasetSummary generateDataset(const DatasetOptions& o, const std::string& root) {
  checkOptions(o);
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the dataset folder: " + ec.message());
  DatasetSummary summary;
  const std::vector<int> todo = scenesToMake(o, summary);
  int to_make = 0;
  for (int first : todo) to_make += int(sceneImagesOf(o, first).size());
  log().info("dataset: {} images ({} drops) to make in {} ({} done before), {} process{}", to_make,
             todo.size(), o.out, summary.resumed,
             std::min<std::size_t>(std::size_t(o.jobs), todo.size()), o.jobs > 1 ? "es" : "");
  std::ofstream log_file(o.out + "/generation_log.jsonl", std::ios::app);
  if (!log_file) throw Error(o.out + "/generation_log.jsonl: cannot write");
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(std::size_t(to_make), "images", "img");
  summary.processes = makeScenes(o, root, todo, [&](const ImageRecord& r) {
    summary.candidates += r.candidates;
    summary.trials += r.trials;
    summary.successes += r.successes - r.reused;
    summary.annotated += r.successes;
    summary.lines += r.lines;
    summary.trial_seconds += r.trial_seconds;
    log_file << imageRecordJson(r).dump() << "\n" << std::flush;
    if (bar) {
      bar->setStatus(fmt::format("{:.1f} grasps/s",
                                 double(summary.trials) / std::max(1e-9, summary.trial_seconds)));
      bar->advance();
    }
  });
  if (bar) bar->finish();
  summary.images = summary.resumed + to_make;
  summary.objects = o.ycb ? std::min(kYcbCount, o.images) : (o.images + o.views - 1) / o.views;
  summary.seconds = secondsSince(start);
  return summary;
}

std::string candidateLogPath(const std::string& stem) { return stem + "_candidates.jsonl"; }

}  // namespace orangesim::dataset
