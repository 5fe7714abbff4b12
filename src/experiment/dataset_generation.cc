#include "experiment/dataset_generation.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/log.h"
#include "core/progress.h"
#include "core/worker_pool.h"
#include "grasp/image_io.h"
#include "grasp/jacquard.h"
#include "render/depth_camera.h"
#include "render/depth_noise.h"

namespace orangesim::experiment {

namespace fs = std::filesystem;
using nlohmann::json;

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ImageRecord, index, name, family, candidates, trials, successes,
                                   lines, seconds, trial_seconds)

namespace {

constexpr double kPi = 3.14159265358979323846;
const char* kYcbObjects[] = {"001_chips_can", "003_cracker_box", "016_pear", "025_mug",
                             "061_foam_brick"};
constexpr int kYcbCount = 5;

// Which object an image shows, and its view number. Procedural objects are numbered in order
// (views consecutive images of one object); the YCB set cycles through its five objects.
struct ImageSlot {
  int object = 0;  // object number (the worker it belongs to: object % jobs)
  int view = 0;
};
ImageSlot slotOf(const DatasetOptions& o, int index) {
  if (o.ycb) return {index % kYcbCount, index / kYcbCount};
  return {index / o.views, index % o.views};
}

struct ObjectFiles {
  std::string name, family, urdf;  // urdf: absolute
};

ObjectFamily familyOf(const DatasetOptions& o, int object) {
  return o.families[std::size_t(object) % o.families.size()];
}

// The object's folder name (and file stem), as prepareObject makes it.
std::string objectNameOf(const DatasetOptions& o, int object) {
  return o.ycb ? kYcbObjects[object] : objectName(familyOf(o, object), object);
}

// Makes (or remakes: the files are the same every time) the object's folder.
ObjectFiles prepareObject(const DatasetOptions& o, const std::string& root, int object) {
  if (o.ycb) {
    const std::string id = objectNameOf(o, object);
    const fs::path dir = fs::path(o.out) / id;
    std::error_code ec;
    fs::copy(fs::path(root) / "objects" / id, dir,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw Error(dir.string() + ": cannot copy the YCB object: " + ec.message());
    // Each YCB object is its own family, so the SGT's table is per object.
    return {id, id, (dir / (id + ".urdf")).string()};
  }
  const ObjectFamily family = familyOf(o, object);
  Rng rng = streamRng(o.seed, 2 * std::uint64_t(object));
  const ProceduralObject p = makeObject(family, object, rng, o.ranges);
  return {p.name, toString(family), writeObject(p, (fs::path(o.out) / p.name).string())};
}

json poseJson(const Pose& p) {
  json rotation = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation.push_back(p.rotation()(r, c));
  const Eigen::Vector3d t = p.translation();
  return {{"translation", {t.x(), t.y(), t.z()}}, {"rotation", rotation}};
}

Pose poseFromJson(const json& j) {
  Pose p = Pose::Identity();
  const auto t = j.at("translation").get<std::vector<double>>();
  const auto r = j.at("rotation").get<std::vector<double>>();
  if (t.size() != 3 || r.size() != 9)
    throw Error("a pose needs 3 translation and 9 rotation numbers");
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = r[std::size_t(i)];
  p.linear() = m;
  p.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return p;
}

// A rotation drawn uniformly (a normalised 4-D Gaussian is a uniform quaternion).
Eigen::Matrix3d randomRotation(Rng& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

sim::SceneDescription planeScene(const std::string& urdf, const Pose& pose,
                                 const GraspTrialSettings& trial, double plane_friction) {
  sim::SceneDescription d;
  d.physics = trial.physics;
  d.boxes.push_back({"plane", Eigen::Vector3d(2, 2, 0.1), Pose(Eigen::Translation3d(0, 0, -0.05)),
                     plane_friction});
  d.bodies.push_back({"object", urdf, pose, false, -1, {}, {}});
  return d;
}

// Drops the object from a random orientation 3 cm above the plane and lets it come to rest (no
// pose change above 0.5 mm or 0.005 rad over 0.1 s), then moves it over the origin. Throws
// SimulationError on a blow-up.
Pose dropObject(const std::string& urdf, const DatasetOptions& o, Rng& rng) {
  Eigen::Matrix3d rotation = randomRotation(rng);
  // Drawn only when asked for, so that datasets without upright objects keep their streams.
  const bool upright = o.upright > 0 && uniform(rng, 0, 1) < o.upright;
  if (upright)
    rotation = Eigen::AngleAxisd(uniform(rng, -kPi, kPi), Eigen::Vector3d::UnitZ()).matrix();
  Pose start = Pose::Identity();
  start.linear() = rotation;
  double bottom = 0;
  {
    const auto probe = sim::SceneModel(planeScene(urdf, start, o.trial, 1.0)).build();
    bottom = probe->body("object").worldBounds().min().z();
  }
  // An upright object is set down (2 mm): a 3 cm fall topples tall, narrow ones.
  start.translation().z() = (upright ? 0.002 : 0.03) - bottom;
  const auto world = sim::SceneModel(planeScene(urdf, start, o.trial, 1.0)).build();
  const sim::Body& object = world->body("object");
  const double dt = world->settings().time_step;
  const int window = std::max(1, int(std::lround(0.1 / dt)));
  Pose last = object.linkPose(-1);
  for (int step = 1; step * dt < o.settle_time; ++step) {
    world->step();
    if (step % window) continue;
    const Pose now = object.linkPose(-1);
    const double moved = (now.translation() - last.translation()).norm();
    const double turned = Eigen::AngleAxisd(now.rotation() * last.rotation().transpose()).angle();
    last = now;
    if (moved < 5e-4 && turned < 5e-3) break;
  }
  const Eigen::AlignedBox3d box = object.worldBounds();
  Pose settled = object.linkPose(-1);
  settled.translation().x() -= box.center().x();
  settled.translation().y() -= box.center().y();
  return settled;
}

struct View {
  render::Camera camera;
  render::Frame frame;
  Eigen::Vector3d target;
};

// The process that made the GL context (0: none yet). A child forked after Mesa has started its
// threads would deadlock in its first draw, so workers are forked only before any rendering.
pid_t g_gl_process = 0;

render::DepthCamera& cameraFor(const render::CameraIntrinsics& k) {
  // One GL context per process, made on first use (after any fork).
  static std::unique_ptr<render::DepthCamera> camera;
  if (!camera || camera->intrinsics().width != k.width || camera->intrinsics().fx != k.fx) {
    camera = std::make_unique<render::DepthCamera>(k);
    g_gl_process = getpid();
  }
  return *camera;
}

View renderView(const DatasetOptions& o, const TrialScene& scene, Rng& rng) {
  const auto world = sim::SceneModel(planeScene(scene.object_urdf, scene.object_pose, o.trial,
                                                scene.plane_friction))
                         .build();
  const Eigen::Vector3d target = world->body("object").worldBounds().center();
  const double distance = uniform(rng, o.min_distance, o.max_distance);
  const double tilt = uniform(rng, o.min_tilt_deg, o.max_tilt_deg) * kPi / 180;
  const double azimuth = uniform(rng, 0, 2 * kPi);
  const Eigen::Vector3d position =
      target + distance * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                          std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
  const render::CameraIntrinsics k = render::CameraIntrinsics::fromFieldOfView(
      o.image_size, o.image_size, o.fov_deg * kPi / 180, 0.1, 4.0);
  View v{render::Camera(k, render::lookAt(position, target)), {}, target};
  v.frame = cameraFor(k).capture(*world, v.camera.worldFromOptical());
  return v;
}

cv::Mat depthMat(const std::vector<float>& d, int w, int h) {
  return cv::Mat(h, w, CV_32F, const_cast<float*>(d.data())).clone();
}

// The trial settings a scene file records (what the SGT replays with).
struct TrialField {
  const char* name;
  double GraspTrialSettings::*member;
};
const TrialField kTrialFields[] = {
    {"pregrasp", &GraspTrialSettings::pregrasp},
    {"approach_speed", &GraspTrialSettings::approach_speed},
    {"close_time", &GraspTrialSettings::close_time},
    {"lift", &GraspTrialSettings::lift},
    {"carry", &GraspTrialSettings::carry},
    {"speed", &GraspTrialSettings::speed},
    {"release_time", &GraspTrialSettings::release_time},
    {"place_tolerance", &GraspTrialSettings::place_tolerance},
    {"min_lift", &GraspTrialSettings::min_lift},
};

json trialJson(const GraspTrialSettings& t) {
  json j = {{"time_step", t.physics.time_step}, {"solver_iterations", t.physics.solver_iterations}};
  for (const TrialField& f : kTrialFields) j[f.name] = t.*f.member;
  return j;
}

GraspTrialSettings trialFromJson(const json& j) {
  GraspTrialSettings t;
  for (const TrialField& f : kTrialFields) t.*f.member = j.at(f.name).get<double>();
  t.physics.time_step = j.at("time_step");
  t.physics.solver_iterations = j.at("solver_iterations");
  return t;
}

json intrinsicsJson(const render::CameraIntrinsics& k) {
  return {{"width", k.width}, {"height", k.height}, {"fx", k.fx},     {"fy", k.fy},
          {"cx", k.cx},       {"cy", k.cy},         {"near", k.near}, {"far", k.far}};
}

std::string imageStem(const DatasetOptions& o, int index, const std::string& object) {
  return (fs::path(o.out) / object / fmt::format("{}_{}", slotOf(o, index).view, object)).string();
}

json recordJson(const ImageRecord& r) { return r; }
ImageRecord recordFromJson(const json& j) { return j.get<ImageRecord>(); }

// Bumped whenever the code changes what an image holds for given options (objects, drop,
// camera, candidates, trial), so that --resume does not mix two generators in one folder.
// 2: objects named "<number>_<family>"; a YCB object's family is its id.
constexpr int kGeneratorVersion = 2;

// Everything that decides an image's content (not how many images, nor how many processes).
json contentOptions(const DatasetOptions& o) {
  json families = json::array();
  for (ObjectFamily f : o.families) families.push_back(toString(f));
  const CandidateOptions& c = o.candidates;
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
             {c.centers, c.angles, c.margin, c.max_opening, c.min_width, c.descent, c.pad_reach,
              c.plane_clearance}},
            {"jaws_cm", o.jaws},
            {"trial", trialJson(o.trial)},
            {"ranges",
             {r.max_stroke, r.max_length, r.density_min, r.density_max, r.max_mass, r.friction_min,
              r.friction_max}},
            {"settle_time", o.settle_time}};
  // Recorded only when used: datasets made before these options existed stay resumable.
  if (o.upright > 0) j["upright"] = o.upright;
  if (o.min_tilt_deg > 0) j["min_tilt_deg"] = o.min_tilt_deg;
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
}

SceneFile sceneFromJson(const json& j, const std::string& dir) {
  SceneFile s;
  {
    s.object = j.at("object").at("name");
    s.family = j.at("object").at("family");
    s.scene.object_urdf = (fs::path(dir) / j.at("object").at("urdf").get<std::string>()).string();
    s.scene.object_pose = poseFromJson(j.at("object_pose"));
    s.scene.plane_friction = j.at("plane_friction");
    s.camera_pose = poseFromJson(j.at("camera").at("pose"));
    const json& k = j.at("camera").at("intrinsics");
    s.intrinsics.width = k.at("width");
    s.intrinsics.height = k.at("height");
    s.intrinsics.fx = k.at("fx");
    s.intrinsics.fy = k.at("fy");
    s.intrinsics.cx = k.at("cx");
    s.intrinsics.cy = k.at("cy");
    s.intrinsics.near = k.at("near");
    s.intrinsics.far = k.at("far");
    s.trial = trialFromJson(j.at("trial"));
    const json& c = j.at("candidate");
    s.candidates.descent = c.at("descent");
    s.candidates.pad_reach = c.at("pad_reach");
    s.candidates.plane_clearance = c.at("plane_clearance");
    s.candidates.margin = c.at("margin");
    s.candidates.max_opening = c.at("max_opening");
  }
  return s;
}

}  // namespace

ImageRecord generateImage(const DatasetOptions& o, const std::string& root, int index) {
  const auto start = std::chrono::steady_clock::now();
  const ImageSlot slot = slotOf(o, index);
  const ObjectFiles object = prepareObject(o, root, slot.object);
  Rng rng = streamRng(o.seed, 2 * std::uint64_t(index) + 1);
  ImageRecord r;
  r.index = index;
  r.name = fmt::format("{}_{}", slot.view, object.name);
  r.family = object.family;

  // The scene as the scene file will give it back (bit for bit), so that a replay from the file
  // builds the very world the annotation's trials ran in.
  json scene_json = {{"object",
                      {{"name", object.name},
                       {"family", object.family},
                       {"urdf", fs::path(object.urdf).filename().string()}}},
                     {"plane_friction", 1.0},
                     {"object_pose", poseJson(dropObject(object.urdf, o, rng))}};
  TrialScene scene{object.urdf, poseFromJson(json::parse(scene_json["object_pose"].dump())), 1.0};
  const View view = renderView(o, scene, rng);
  const render::Frame& f = view.frame;
  const cv::Mat perfect = depthMat(f.depth, f.width, f.height);
  cv::Mat mask(f.height, f.width, CV_8U, cv::Scalar(0));
  std::uint32_t object_id = 0;
  for (std::uint32_t id = 0; id < f.id_names.size(); ++id)
    if (f.id_names[id] == "object") object_id = id;
  for (int i = 0; i < f.width * f.height; ++i)
    if (object_id && f.ids[std::size_t(i)] == object_id) mask.data[i] = 255;

  const std::string stem = imageStem(o, index, object.name);
  grasp::writeDepthTiff(stem + "_perfect_depth.tiff", perfect);
  const render::DepthPair pair =
      render::jacquardDepthPair(f.depth, view.camera.intrinsics(), render::DepthNoise{},
                                o.seed * 1000003u + std::uint64_t(index));
  grasp::writeDepthTiff(stem + "_stereo_depth.tiff", depthMat(pair.stereo, f.width, f.height));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  grasp::writeImage(stem + "_RGB.png", bgr);
  grasp::writeImage(stem + "_mask.png", mask);

  scene_json["camera"] = {{"pose", poseJson(view.camera.worldFromOptical())},
                          {"intrinsics", intrinsicsJson(view.camera.intrinsics())}};
  scene_json["trial"] = trialJson(o.trial);
  scene_json["candidate"] = {{"descent", o.candidates.descent},
                             {"pad_reach", o.candidates.pad_reach},
                             {"plane_clearance", o.candidates.plane_clearance},
                             {"margin", o.candidates.margin},
                             {"max_opening", o.candidates.max_opening}};
  // Everything below runs on the scene as read back from its file, and each grasp is executed
  // from its rectangle as read back from the grasps file: a replay computes the same numbers.
  const SceneFile sf = sceneFromJson(json::parse(scene_json.dump()), fs::path(stem).parent_path());
  const render::Camera camera(sf.intrinsics, sf.camera_pose);
  CandidateOptions candidate_options = o.candidates;
  candidate_options.descent = sf.candidates.descent;
  candidate_options.pad_reach = sf.candidates.pad_reach;
  candidate_options.plane_clearance = sf.candidates.plane_clearance;
  candidate_options.margin = sf.candidates.margin;
  candidate_options.max_opening = sf.candidates.max_opening;

  // Candidates, each executed; a success is tried with the other jaws too.
  const std::vector<Candidate> candidates =
      sampleCandidates(perfect, mask, camera, candidate_options, rng);
  r.candidates = int(candidates.size());
  const GraspTrials trials(sf.scene, root, sf.trial, o.jaws);
  const auto trial_start = std::chrono::steady_clock::now();
  std::vector<grasp::GraspRect> lines;
  const double fx = camera.intrinsics().fx;
  for (const Candidate& c : candidates) {
    // The gripper pose comes from the rectangle as its grasps line reads back; the jaw does not
    // move the gripper, so one pose serves every jaw size.
    grasp::GraspRect rect = c.rect;
    rect.jaw = 0.01 * o.jaws[0] * fx / c.depth;
    rect = grasp::parseJacquardLine(grasp::toJacquardLine(rect), stem, 0);
    GraspCandidate g;
    if (!graspFromRect(rect, perfect, camera, candidate_options, g)) continue;
    for (std::size_t j = 0; j < o.jaws.size(); ++j) {
      g.jaw_cm = o.jaws[j];
      const TrialOutcome t = trials.run(g);
      ++r.trials;
      if (!t.success) {
        if (j == 0) break;
        continue;
      }
      if (j == 0) ++r.successes;
      rect.jaw = 0.01 * o.jaws[j] * fx / c.depth;
      lines.push_back(rect);
    }
  }
  r.trial_seconds = secondsSince(trial_start);
  r.lines = int(lines.size());
  r.seconds = secondsSince(start);

  scene_json["jaws_cm"] = o.jaws;
  scene_json["seed"] = o.seed;
  scene_json["index"] = index;
  scene_json["statistics"] = recordJson(r);
  writeFileAtomically(stem + "_scene.json", scene_json.dump(1) + "\n");
  std::string text;
  for (const auto& g : lines) text += grasp::toJacquardLine(g) + "\n";
  writeFileAtomically(stem + "_grasps.txt", text);
  return r;
}

std::string sceneFileOf(const std::string& grasps_file) {
  const std::string suffix = "_grasps.txt";
  if (grasps_file.size() < suffix.size() ||
      grasps_file.compare(grasps_file.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw Error(grasps_file + ": not a Jacquard grasps file (*_grasps.txt)");
  return grasps_file.substr(0, grasps_file.size() - suffix.size()) + "_scene.json";
}

SceneFile readSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the scene file");
  try {
    return sceneFromJson(json::parse(in), fs::path(path).parent_path().string());
  } catch (const json::exception& e) {
    throw Error(path + ": not a scene file (" + e.what() + ")");
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

DatasetSummary generateDataset(const DatasetOptions& o, const std::string& root) {
  checkOptions(o);
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the dataset folder: " + ec.message());
  // Which images are done: their grasps file exists (written last).
  std::vector<int> todo;
  DatasetSummary summary;
  for (int i = 0; i < o.images; ++i) {
    if (fs::exists(imageStem(o, i, objectNameOf(o, slotOf(o, i).object)) + "_grasps.txt"))
      ++summary.resumed;
    else
      todo.push_back(i);
  }
  if (summary.resumed > 0 && !o.resume)
    throw Error(
        fmt::format("{}: holds {} images of this dataset already; pass --resume to go on "
                    "or choose another folder",
                    o.out, summary.resumed));
  checkSameOptions(o);
  log().info("dataset: {} images to make in {} ({} done before), {} process{}", todo.size(), o.out,
             summary.resumed, std::min<std::size_t>(std::size_t(o.jobs), todo.size()),
             o.jobs > 1 ? "es" : "");
  std::ofstream log_file(o.out + "/generation_log.jsonl", std::ios::app);
  if (!log_file) throw Error(o.out + "/generation_log.jsonl: cannot write");
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(todo.size(), "images", "img");
  auto account = [&](const ImageRecord& r) {
    summary.candidates += r.candidates;
    summary.trials += r.trials;
    summary.successes += r.successes;
    summary.lines += r.lines;
    summary.trial_seconds += r.trial_seconds;
    log_file << recordJson(r).dump() << "\n" << std::flush;
    if (bar) {
      bar->setStatus(fmt::format("{:.1f} grasps/s",
                                 double(summary.trials) / std::max(1e-9, summary.trial_seconds)));
      bar->advance();
    }
  };

  int jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  if (jobs > 1 && g_gl_process == getpid()) {
    log().warn(
        "dataset: this process has rendered already, so it cannot fork workers safely; "
        "working in one process");
    jobs = 1;
  }
  // Workers own whole objects (object % jobs), so no two write one object's folder.
  WorkerPool pool;
  pool.jobs = jobs;
  pool.worker_of = [&](int i) { return slotOf(o, i).object; };
  try {
    runInWorkers(
        pool, todo,
        [&](int i) {
          if (jobs == 1) return recordJson(generateImage(o, root, i)).dump();
          try {
            return recordJson(generateImage(o, root, i)).dump();
          } catch (const std::exception& e) {
            throw Error(fmt::format("image {}: {}", i, e.what()));
          }
        },
        [&](int, const std::string& line) { account(recordFromJson(json::parse(line))); });
  } catch (const Error& e) {
    if (jobs == 1) throw;
    throw Error(std::string("dataset generate: ") + e.what() +
                " (the images done are kept; --resume goes on)");
  }
  if (bar) bar->finish();
  summary.images = summary.resumed + int(todo.size());
  summary.objects = o.ycb ? std::min(kYcbCount, o.images) : (o.images + o.views - 1) / o.views;
  summary.seconds = secondsSince(start);
  return summary;
}

}  // namespace orangesim::experiment
