// cli: `orangesim dataset ...` — making datasets: `generate` in the simulator (Jacquard's way:
// every grasp executed), `synth` the analytic sample.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/log.h"
#include "dataset/dataset_generation.h"
#include "dataset/dataset_merge.h"
#include "grasp/dataset.h"
#include "grasp/image_io.h"
#include "grasp/pictures.h"
#include "grasp/synthetic_dataset.h"
#include "sweep/sweep_run.h"

namespace orangesim::cli {
namespace {

struct SynthArgs {
  std::string out;
  bool no_progress = false, overwrite = false;
  grasp::SynthOptions options;
};

void runSynth(const SynthArgs& a) {
  prepareOut(a.out, a.overwrite);
  const auto s = grasp::writeSyntheticDataset(a.out, a.options, !a.no_progress);
  std::cout << fmt::format("wrote {} images, {} grasp lines ({:.1f} per image) to {} in {:.1f} s\n",
                           s.images, s.grasps, double(s.grasps) / s.images, a.out, s.seconds);
}

struct GenerateArgs {
  dataset::DatasetOptions o;
  std::string objects = "all";
  std::string approach = "axis";
  std::string centres = "graspable";
  double trial_rate = 1 / o.trial.physics.time_step;
  std::vector<double> distance{o.min_distance, o.max_distance};
  std::string root = defaultProjectRoot();
  std::string shard = "1/1";
  bool no_progress = false;
};

void runGenerate(GenerateArgs& a) {
  if (a.objects == "ycb") {
    a.o.ycb = true;
  } else {
    a.o.families = dataset::parseObjectFamilies(a.objects);
  }
  a.o.candidates.approach = *trial::approachAxisNamed(a.approach);  // checked by the option
  a.o.candidates.centres =
      a.centres == "mask" ? dataset::CentreSampling::kMask : dataset::CentreSampling::kGraspable;
  a.o.trial.physics.time_step = 1 / a.trial_rate;
  a.o.min_distance = a.distance.at(0);
  a.o.max_distance = a.distance.at(1);
  a.o.progress = !a.no_progress;
  const sweep::Shard shard = sweep::parseShard(a.shard);
  a.o.shard_index = shard.index;
  a.o.shard_count = shard.count;
  const dataset::DatasetSummary s = dataset::generateDataset(a.o, a.root);
  const int made = s.images - s.resumed;
  if (made == 0) {
    std::cout << fmt::format("{}: complete already ({} images of {} objects), nothing to make\n",
                             a.o.out, s.images, s.objects);
    return;
  }
  // Core-minutes: the wall time times the processes that worked (the machine's cores at most).
  const double core_minutes = s.seconds / 60 * std::max(1, s.processes);
  std::cout << fmt::format(
      "{}: {} images of {} objects ({} made now, {} before) in {:.1f} s\n"
      "  {} candidates, {} executed grasps ({:.1f} per second of trial time, summed over "
      "processes), {:.1f} % of candidates succeeded, {:.1f} grasp lines per image\n"
      "  {} successful grasps annotated: {:.1f} per image, {:.0f} per core-minute ({} "
      "process{})\n",
      a.o.out, s.images, s.objects, made, s.resumed, s.seconds, s.candidates, s.trials,
      double(s.trials) / std::max(1e-9, s.trial_seconds),
      100.0 * double(s.successes) / std::max(1L, s.candidates), double(s.lines) / std::max(1, made),
      s.annotated, double(s.annotated) / std::max(1, made),
      double(s.annotated) / std::max(1e-9, core_minutes), s.processes, s.processes > 1 ? "es" : "");
}

void addSynthCommand(CLI::App* dataset) {
  auto args = std::make_shared<SynthArgs>();
  CLI::App* synth = dataset->add_subcommand(
      "synth", "Analytic sample: boxes and cylinders seen from above, dense antipodal annotations");
  synth->add_option("--out", args->out, "output folder")->required();
  synth->add_option("--images", args->options.images, "number of images")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  synth->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  synth->add_option("--size", args->options.image_size, "image size in pixels (square)")
      ->check(CLI::Range(32, 8192))
      ->capture_default_str();
  synth->add_option("--max-objects", args->options.max_objects, "objects per image, 1 to N")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  synth->add_option("--views", args->options.views_per_object, "images per object folder")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  synth->add_flag("--stereo", args->options.stereo,
                  "also write _stereo_depth.tiff (depth + noise)");
  synth->add_flag("--no-progress", args->no_progress, "no progress bar");
  addOverwriteFlag(*synth, args->overwrite);
  synth->callback([args] { runSynth(*args); });
}

// generate's options on the camera: size, field of view, tilt, distance.
void addCameraOptions(CLI::App* g, GenerateArgs& gen) {
  dataset::DatasetOptions& o = gen.o;
  g->add_option("--size", o.image_size, "image size in pixels (square)")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  g->add_option("--fov", o.fov_deg, "camera field of view, degrees")
      ->check(CLI::Range(10.0, 120.0))
      ->capture_default_str();
  g->add_option("--max-tilt", o.max_tilt_deg,
                "camera tilt from straight down, drawn up to this many degrees (the robot's "
                "head camera looks down at about 40)")
      ->capture_default_str();
  g->add_option("--min-tilt", o.min_tilt_deg, "the least camera tilt drawn, degrees")
      ->capture_default_str();
  g->add_option("--distance", gen.distance, "camera distance to the object's centre, MIN,MAX in m")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
}

// generate's options on the candidates: how many, where, their opening, the pre-check, the
// approach, the jaws.
void addCandidateOptions(CLI::App* g, GenerateArgs& gen) {
  dataset::DatasetOptions& o = gen.o;
  g->add_option("--centers", o.candidates.centers, "grasp centres drawn per image")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_option("--angles", o.candidates.angles, "grasp angles per centre")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_option("--margin", o.candidates.margin,
                "m of opening beyond the material seen on each side of a candidate, as far as "
                "the stroke and the space seen beside the material (a finger's room) allow")
      ->check(CLI::Range(0.0, 0.04))
      ->capture_default_str();
  g->add_option("--min-margin", o.candidates.min_margin,
                "m of opening beyond the material on each side at least (the stroke cuts "
                "--margin down to it for wide material)")
      ->check(CLI::Range(0.0, 0.04))
      ->capture_default_str();
  g->add_option("--centres", gen.centres,
                "where candidates' centres are drawn: graspable (where some closing line spans "
                "material the stroke can hold) or mask (anywhere on the object)")
      ->check(CLI::IsMember({"graspable", "mask"}))
      ->capture_default_str();
  g->add_option("--antipodal", o.candidates.antipodal_deg,
                "pre-check: keep candidates whose contacts' edge normals lie within this many "
                "degrees of the closing line (0: off)")
      ->capture_default_str();
  g->add_option("--approach", gen.approach,
                "the protocol's approach: axis (Jacquard's: along the camera's optical axis), "
                "level (the closing level, the approach the axis turned as little as that "
                "needs) or vertical (straight down)")
      ->check(CLI::IsMember({"axis", "level", "vertical"}))
      ->capture_default_str();
  g->add_flag("--log-candidates", o.log_candidates,
              "also write each image's candidates with their rectangles, contact angles and "
              "outcomes (<stem>_candidates.jsonl, which dataset draw --candidates pictures)");
  g->add_option("--jaws", o.jaws,
                "jaw sizes in cm: every candidate is tried with the first, a success with the "
                "others too")
      ->delimiter(',')
      ->check(CLI::IsMember({1, 2, 3, 4, 6}))
      ->capture_default_str();
}

// generate's options on the trials' physics and motion.
void addTrialOptions(CLI::App* g, GenerateArgs& gen) {
  dataset::DatasetOptions& o = gen.o;
  g->add_option("--trial-rate", gen.trial_rate,
                "physics steps per second in the trials and the drop (the robot's holds take 240)")
      ->check(CLI::Range(60.0, 2000.0))
      ->capture_default_str();
  g->add_option("--trial-speed", o.trial.speed,
                "m/s of the gripper while it lifts, carries and puts the object down")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  g->add_option("--approach-speed", o.trial.approach_speed,
                "m/s of the gripper's approach from the pre-grasp")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  g->add_option("--pregrasp", o.trial.pregrasp,
                "m back along the approach where the gripper starts")
      ->check(CLI::Range(0.01, 0.3))
      ->capture_default_str();
  g->add_option("--trial-iterations", o.trial.physics.solver_iterations,
                "solver iterations per physics step at most, in the trials and the drop (the "
                "robot's holds take 50)")
      ->check(CLI::Range(1, 500))
      ->capture_default_str();
}

void addGenerateCommand(CLI::App* dataset) {
  auto gen = std::make_shared<GenerateArgs>();
  dataset::DatasetOptions& o = gen->o;
  CLI::App* g = dataset->add_subcommand(
      "generate",
      "Jacquard's way in the simulator: drop objects, render, execute candidate grasps with the "
      "free gripper, keep the successful ones");
  g->add_option("--out", o.out, "dataset folder")->required();
  g->add_option("--images", o.images, "number of images")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_option("--objects", gen->objects,
                "all, a comma-separated list of families (box, cylinder, sphere, ellipsoid, pear, "
                "bottle, vase, mug, bowl, l_bar, t_bar, torus), or ycb (the five YCB objects: a "
                "test set of their own)")
      ->capture_default_str();
  g->add_option("--views", o.views, "images per object")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_option("--scene-views", o.scene_views,
                "images per drop: the first view's grasps are executed once and annotated in "
                "every one of them (along its optical axis, at other distances, rolls and "
                "offsets) where they read back to the grasp executed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_option("--seed", o.seed, "random seed (the same seed gives the same dataset)")
      ->capture_default_str();
  g->add_option("--first-object", o.first_object,
                "number of the first object: a set begun at N holds the objects a set of the "
                "same seed holds from its Nth on (two sets in one tree then share no name)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  g->add_option("--jobs", o.jobs, "worker processes")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  g->add_flag("--resume", o.resume, "go on with a dataset that was stopped");
  g->add_option("--shard", gen->shard,
                "K/N: make only the objects whose number is K-1 modulo N, into a folder of their "
                "own (dataset merge joins the shards)")
      ->capture_default_str();
  addCameraOptions(g, *gen);
  g->add_option("--upright", o.upright,
                "share of the objects stood upright as made (a random turn about the vertical) "
                "instead of dropped from a random orientation")
      ->capture_default_str();
  g->add_option("--table", o.table,
                "share of the drops set on a finite table, its edge 1-15 cm beyond the object "
                "and the floor below it, instead of the plane")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  addCandidateOptions(g, *gen);
  addTrialOptions(g, *gen);
  g->add_option("--root", gen->root, "project folder holding robots/ and objects/");
  g->add_flag("--no-progress", gen->no_progress, "no progress bar");
  g->callback([gen] { runGenerate(*gen); });
}

struct DrawArgs {
  std::string dataset, out;
  int first = 0, count = 8;
  bool candidates = false, overwrite = false;
};

// The colour (BGR) of a candidate's outcome in the candidates' pictures.
cv::Scalar outcomeColour(const std::string& reason) {
  static const std::map<std::string, cv::Scalar> colours{
      {"success", {40, 200, 40}},    {"sim error", {40, 40, 230}},
      {"not lifted", {0, 140, 255}}, {"missed", {230, 130, 40}},
      {"dropped", {200, 40, 200}},   {"not at the place", {0, 220, 220}}};
  const auto it = colours.find(reason);
  return it == colours.end() ? cv::Scalar(160, 160, 160) : it->second;
}

// The candidates of `candidates_jsonl` (dataset generate --log-candidates) drawn over `picture`,
// each in its outcome's colour. Throws Error naming the file and line of a line that is not a
// candidate.
void drawCandidates(const std::string& candidates_jsonl, cv::Mat& picture) {
  std::ifstream in(candidates_jsonl);
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      grasp::GraspRect g;
      g.center = {j.at("center_px").at(0).get<double>(), j.at("center_px").at(1).get<double>()};
      g.angle = j.at("angle_rad").get<double>();
      g.opening = j.at("opening_px").get<double>();
      g.jaw = j.at("jaw_px").get<double>();
      grasp::drawGrasp(picture, g, outcomeColour(j.at("reason").get<std::string>()));
    } catch (const nlohmann::json::exception& e) {
      throw fileError(candidates_jsonl, line_number,
                      std::string("not a candidate (made by dataset generate --log-candidates "
                                  "since 2026-12-20?): ") +
                          e.what());
    }
  }
}

// Each image's depth with its annotated grasps drawn (one colour per jaw size's line, the jaws
// thick), for looking at what a dataset holds; with `candidates`, each image's candidates too,
// coloured by outcome, in a picture of their own.
void runDraw(const DrawArgs& a) {
  const grasp::Dataset d = grasp::Dataset::open(a.dataset);
  prepareOut(a.out, a.overwrite);
  std::filesystem::create_directories(a.out);
  int drawn = 0, logs = 0;
  for (int i = a.first; i < std::min(int(d.size()), a.first + a.count); ++i, ++drawn) {
    const grasp::Sample& sample = d.samples()[std::size_t(i)];
    const cv::Mat depth = grasp::depthToBgr(d.depth(std::size_t(i)));
    cv::Mat picture = depth.clone();
    for (const grasp::GraspRect& g : d.grasps(std::size_t(i)))
      grasp::drawGrasp(picture, g, cv::Scalar(40, 200, 40));
    grasp::writeImage(a.out + "/" + sample.name + "_grasps.png", picture);
    const std::string log = dataset::candidateLogPath(
        (std::filesystem::path(sample.grasps).parent_path() / sample.name).string());
    if (!a.candidates || !std::filesystem::exists(log)) continue;
    cv::Mat candidates = depth.clone();
    drawCandidates(log, candidates);
    grasp::writeImage(a.out + "/" + sample.name + "_candidates.png", candidates);
    ++logs;
  }
  if (a.candidates && logs == 0)
    throw Error(a.dataset +
                ": none of the images drawn has a candidates log (<stem>_candidates"
                ".jsonl, from dataset generate --log-candidates)");
  std::cout << fmt::format("drew {} images of {} to {}{}\n", drawn, a.dataset, a.out,
                           a.candidates ? fmt::format(" ({} with their candidates)", logs) : "");
}

void addDrawCommand(CLI::App* dataset) {
  auto args = std::make_shared<DrawArgs>();
  CLI::App* draw = dataset->add_subcommand(
      "draw", "Draw a dataset's annotated grasps over its depth images (PNG per image)");
  draw->add_option("--dataset", args->dataset, "dataset folder")->required();
  draw->add_option("--out", args->out, "folder for the pictures")->required();
  addOverwriteFlag(*draw, args->overwrite);
  draw->add_option("--first", args->first, "the first image (in the dataset's order)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  draw->add_option("--count", args->count, "how many images")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  draw->add_flag("--candidates", args->candidates,
                 "also draw each image's candidates in their outcome's colour (success green, "
                 "sim error red, not lifted orange, missed blue, dropped magenta, not at the "
                 "place yellow), from the <stem>_candidates.jsonl of --log-candidates");
  draw->callback([args] { runDraw(*args); });
}

}  // namespace

void addMergeCommand(CLI::App* dataset) {
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* merge = dataset->add_subcommand(
      "merge", "Join the shards of a generated set (--shard K/N) into one: every image once");
  merge->add_option("shards", *shards, "the shards' folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", *out, "the merged set's folder")->required();
  auto overwrite = std::make_shared<bool>(false);
  addOverwriteFlag(*merge, *overwrite);
  merge->callback([shards, out, overwrite] {
    prepareOut(*out, *overwrite);
    const dataset::MergeSummary s = dataset::mergeDatasets(*shards, *out);
    log().info("dataset merge: {} images of {} objects ({} files) from {} shards into {}", s.images,
               s.objects, s.files, shards->size(), *out);
  });
}

void addDatasetCommand(CLI::App& app) {
  CLI::App* dataset = app.add_subcommand("dataset", "Make grasp datasets in Jacquard's layout");
  dataset->require_subcommand(1, 1);
  addSynthCommand(dataset);
  addGenerateCommand(dataset);
  addDrawCommand(dataset);
  addConfirmCommand(dataset);
  addMergeCommand(dataset);
}

}  // namespace orangesim::cli
